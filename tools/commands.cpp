// The meo command table and help (docs/ARCHITECTURE.md, "The command line"). To add a command:
// declare its function below and add one row to command_table().
#include "commands.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "cli_common.hpp"
#include "meo/core/log.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/meo_common.h"
#include "train_usage.hpp"

namespace meo::cli {
int cmd_info(int argc, char** argv);
int cmd_convert(int argc, char** argv);
int cmd_render_module(int argc, char** argv);  // cli_modules.cpp
int cmd_run(int argc, char** argv);
int cmd_query(int argc, char** argv);
int cmd_edit(int argc, char** argv);
int cmd_chat_module(int argc, char** argv);  // cli_modules.cpp
int cmd_dataset(int argc, char** argv);
int cmd_train(int argc, char** argv);
int cmd_inbetween(int argc, char** argv);
int cmd_view_module(int argc, char** argv);   // cli_modules.cpp
int cmd_serve_module(int argc, char** argv);  // cli_modules.cpp
int cmd_doctor(int argc, char** argv);

namespace {

// Option texts several commands share.
#define MEO_INPUT_OPTIONS                                                                               \
  "  Motions are read from .bvh, .gltf, .glb and .fbx and written as .bvh, .gltf or .glb (the format\n" \
  "  follows the extension).\n"                                                                         \
  "  --input-fps N    BVH: use N frames per second instead of the file header's (1 to 10000)\n"         \
  "  --units U        BVH: metres per file unit: m, cm, mm, inch, cmu or a number (detected)\n"         \
  "  --animation NAME|N  glTF/FBX: which animation (default the first)\n"                               \
  "  --skin NAME|N    glTF: which skin (default the first)\n"                                           \
  "  --sample-fps N   glTF/FBX: the frame rate keys are resampled to (default: from the key times)\n"   \
  "  --template T.glb glTF output: keep this file's meshes and skin, replace its animation\n"           \
  "  --rig NAME|MAP.json  a built-in rig map (cc, daz, cmu31, bandai, mixamo, smpl) or a JSON rig map\n"

#define MEO_SESSION_OPTIONS                                                                             \
  MEO_INPUT_OPTIONS                                                                                     \
  "  --start S --end S    load only this part of the clip (seconds); the output is that part\n"         \
  "  --playhead F     the frame \"right here\" / get_current_frame() refers to (default 0)\n"           \
  "  --window SECONDS transition length on each side of an edit (default 0.75, at most 10)\n"           \
  "  --infiller auto|diffusion|spline  auto (default): the spline, which the learned infill does not\n" \
  "                   beat (docs/BENCHMARKS.md); diffusion: the model in models/ or $MEO_MODEL_DIR\n"   \
  "  --model-dir DIR  the diffusion model folder (root.pt/.json, body.pt/.json)\n"                      \
  "  --steps N        DDIM steps per model (0: the model's own count)\n"

#define MEO_TRANSLATOR_OPTIONS                                                                           \
  "  --llm            translate with an OpenAI-compatible endpoint instead of the offline rules\n"       \
  "  --llm-url URL --llm-model NAME  the endpoint (else MEO_LLM_BASE_URL, MEO_LLM_MODEL; the key from\n" \
  "                   MEO_LLM_API_KEY; OPENAI_API_KEY for api.openai.com only)\n"                        \
  "  --llm-temperature T --llm-timeout S --llm-tries N --llm-max-tokens N --llm-seed N  the request's\n" \
  "                   settings (else MEO_LLM_TEMPERATURE, MEO_LLM_TIMEOUT, MEO_LLM_TRIES, ...; see\n"    \
  "                   docs/NATURAL_LANGUAGE.md)\n"                                                       \
  "  --llm-structured schema|grammar|none  the JSON schema (default), a GBNF grammar (llama.cpp's\n"     \
  "                   server) or neither (else MEO_LLM_STRUCTURED)\n"

#define MEO_OUTPUT_OPTIONS                                                                            \
  "  -o OUT.bvh       the edited motion, on the clip's own rig\n"                                     \
  "  --canonical      write it on the canonical 22-joint body instead\n"                              \
  "  --report R.json  the edit report: resolved frames, fidelity checks, G-MPJPE (meo-edit-report)\n" \
  "  --quiet          no summary on stdout\n"

void query_lists(FILE* out) {
  std::fprintf(out, "joints: %s\nmoments: %s\n", program::join_words(program::joint_names()).c_str(),
               program::join_words(program::joint_moments()).c_str());
}

// Describing, converting, drawing and querying a clip, and running programs on it.
std::vector<Command> clip_commands() {
  return {
      {"info", "rig, joints, frame rate, duration, body height and the canonical joints mapped",
       "usage: meo info FILE.bvh [--input-fps N] [--units U] [--rig NAME|MAP.json]\n"
       "  Describes a clip before editing it: its joints, frames, units, the rig meo recognised and\n"
       "  which of its joints each canonical joint comes from.\n" MEO_INPUT_OPTIONS,
       cmd_info},
      {"convert", "rewrite a BVH, optionally trimmed, resampled or mapped onto the canonical body",
       "usage: meo convert IN.bvh OUT.bvh [--fps N] [--canonical] [--start S] [--end S]\n"
       "                   [--input-fps N] [--units U] [--rig NAME|MAP.json]\n"
       "  (OUT.bvh may also be given as -o OUT.bvh)\n"
       "  --fps N          resample to N frames per second\n"
       "  --canonical      map onto the canonical 22-joint body\n"
       "  --start S --end S    keep only this part (seconds)\n" MEO_INPUT_OPTIONS,
       cmd_convert},
      {"render", "filmstrip picture, side and front views; the source in grey, edits in colour",
       "usage: meo render IN.bvh [EDITED.bvh ...] -o OUT.png [--frames N] [--start S] [--end S]\n"
       "                  [--at F,F,...] [--peaks feet|hands] [--size PX] [--title T]\n"
       "  With one or more edited motions (up to three), one block of rows each over IN.bvh.\n"
       "  --frames N       how many frames (1 to 64, default 8), spread over --start..--end\n"
       "  --at F,F,...     exactly these frames\n"
       "  --peaks feet|hands  the frames where the feet (or hands) are highest\n"
       "  --size PX        height of one view in pixels (80 to 600, default 220)\n"
       "  --title T        the picture's title\n" MEO_INPUT_OPTIONS,
       cmd_render_module},
      {"run", "run an MEO program (Python subset or JSON) on a BVH",
       "usage: meo run PROGRAM.py|PROGRAM.json|- IN.bvh -o OUT.bvh [--report R.json] [--canonical]\n"
       "               [--playhead F] [--start S] [--end S] [--window SECONDS] [--quiet]\n"
       "  Runs a program (docs/MEO_LANGUAGE.md; - reads it from stdin) and writes the edit on the\n"
       "  file's own rig.\n" MEO_OUTPUT_OPTIONS MEO_SESSION_OPTIONS,
       cmd_run},
      {"query", "the frames a program's time functions resolve to; ground contacts; important frames",
       "usage: meo query IN.bvh --joint JOINT --moment MOMENT [--verb]\n"
       "       meo query IN.bvh --contacts | --important\n"
       "  --joint J --moment M  the frame where joint J reaches moment M\n"
       "  --verb           also the next significant extremum after it (as a verb's time resolves)\n"
       "  --contacts       when each foot is on the ground\n"
       "  --important      the extremes of each hand and foot that edits preserve outside their window\n"
       "  --start S --end S    look only at this part (seconds)\n" MEO_INPUT_OPTIONS,
       cmd_query, query_lists},
  };
}

// Editing from plain language, datasets, and the viewer and web editor.
std::vector<Command> edit_commands() {
  return {
      {"edit", "edit a BVH from one plain-language instruction (\"kick higher\")",
       "usage: meo edit IN.bvh \"INSTRUCTION\" -o OUT.bvh [--context \"a person kicks with the right leg\"]\n"
       "                [--report R.json] [--canonical] [--playhead F] [--start S] [--end S]\n"
       "                [--llm [--llm-url URL] [--llm-model NAME]]\n"
       "  Translates the instruction into a program (docs/NATURAL_LANGUAGE.md), prints it and runs it.\n"
       "  --context TEXT   describes the motion, for the translator\n" MEO_OUTPUT_OPTIONS MEO_TRANSLATOR_OPTIONS
           MEO_SESSION_OPTIONS,
       cmd_edit},
      {"chat", "an interactive editing session: instructions, corrections, undo, :save, :render",
       "usage: meo chat IN.bvh [--context \"a person kicks with the right leg\"] [--start S] [--end S]\n"
       "                [--llm [--llm-url URL] [--llm-model NAME]] [--quiet]\n"
       "  Each line is an instruction (\"kick higher\", \"no, the other leg\", \"undo\") or a command:\n"
       "  :history :program [N] :undo :save FILE [N] :render FILE [N] :strip FILE :playhead F\n"
       "  :context TEXT :run PROGRAM_FILE :help :quit. On a terminal, lines can be edited and earlier\n"
       "  ones recalled with the arrow keys; the history is kept in $MEO_HISTORY or ~/.meo_history\n"
       "  (the last 1000 lines; MEO_HISTORY= empty keeps none).\n"
       "  --context TEXT   describes the motion, for the translator\n"
       "  --quiet          do not print each edit's program\n" MEO_TRANSLATOR_OPTIONS MEO_SESSION_OPTIONS,
       cmd_chat_module},
      {"dataset", "build diffusion training windows from the mocap manifest",
       "usage: meo dataset --split train|holdout -o DIR [--manifest ../shared/data/mocap/MANIFEST.tsv]\n"
       "                   [--fps 20] [--window 60] [--stride 20] [--speeds 1] [--max-files N]\n"
       "                   [--no-mirror] [--normalisation-from TRAIN_DIR/dataset.json] [--quiet]\n"
       "  --speeds 0.8,1,1.25  also adds each file played 0.8x and 1.25x as fast (train sets)\n"
       "  --no-mirror      do not add the left-right mirrored copies\n"
       "  --normalisation-from F  a holdout set uses its train set's normalisation\n"
       "  --max-files N    stop after N files (0: all)\n",
       cmd_dataset},
      {"view", "one offline HTML page playing the source (grey) and each edit (colour) with a timeline",
       "usage: meo view SRC.bvh [EDITED.bvh ...] [--report R.json ...] -o VIEW.html [--start S] [--end S]\n"
       "  One self-contained HTML page (works offline from file://): SRC in grey, each edit in colour.\n"
       "  With EDITED files, give no --report or one per EDITED file, in the same order; with\n"
       "  --report alone, each report's program is run again on SRC to make the edit.\n"
       "  --title T        the page title\n" MEO_SESSION_OPTIONS,
       cmd_view_module},
      {"serve", "a local web editor: viewer, instructions, the motion stack, programs, reports",
       "usage: meo serve CLIP.bvh [--port N] [--host ADDR] [--start S] [--end S] [--context TEXT] [--llm]\n"
       "  A local web editor on http://127.0.0.1:N/ (docs/WEB_EDITOR.md), with BVH and GLB downloads of\n"
       "  every motion; a .glb or .gltf CLIP is the GLB downloads' template (--template T.glb: another).\n"
       "  --port N         the port (default 8765; 0 picks a free one)\n"
       "  --host ADDR      listen on another address than 127.0.0.1 (prints a warning: anyone who can\n"
       "                   reach it can edit and download)\n"
       "  --context TEXT   describes the motion, for the translator\n" MEO_TRANSLATOR_OPTIONS MEO_SESSION_OPTIONS,
       cmd_serve_module},
  };
}

// In-betweening, training and the check of what was found.
std::vector<Command> more_commands() {
  return {
      {"inbetween", "regenerate the frames strictly between two times; frames outside and the keys are kept",
       "usage: meo inbetween IN.bvh --from S --to S [--key S ...] -o OUT.bvh\n"
       "               [--infiller auto|diffusion|spline|residual] [--model-dir DIR] [--steps N] [--canonical]\n"
       "               [--input-fps N] [--units U] [--rig NAME|MAP.json]\n"
       "  Regenerates the frames strictly between --from and --to (seconds); frames outside the gap\n"
       "  and the frames at each --key (seconds, inside the gap; repeat it or give S,S,...) are kept\n"
       "  bit-identical.\n"
       "  --infiller auto|diffusion|spline|residual  auto (default): the spline; diffusion: the learned\n"
       "                   infill; residual: the residual in-betweener (models/inbetween.pt/.json)\n"
       "  --model-dir DIR  the model folder;  --steps N  DDIM steps (0: the model's own)\n"
       "  --canonical      write the canonical 22-joint body instead of the clip's own rig\n" MEO_INPUT_OPTIONS,
       cmd_inbetween},
      {"train", "train the diffusion infill model on a dataset (resumable; needs libtorch)", kTrainUsage, cmd_train},
      {"doctor", "what was found and what is missing (modules, model, LLM settings, Blender), with fixes",
       "usage: meo doctor [--rig MAP.json]\n"
       "  One line per part: found, missing (with what it is needed for and the fix) or broken (there but\n"
       "  refused). Exit status 1 when a part is broken.\n"
       "  --rig MAP.json   also check that this JSON rig map names every required joint\n",
       cmd_doctor},
  };
}

// Built on first use, not at start-up (docs/ARCHITECTURE.md, "The command line"), in the order
// `meo help` lists the commands.
const std::vector<Command>& command_table() {
  static const std::vector<Command> table = [] {
    std::vector<Command> all = clip_commands();
    for (auto part : {edit_commands(), more_commands()}) all.insert(all.end(), part.begin(), part.end());
    return all;
  }();
  return table;
}

const Command* g_active = nullptr;  // the command running, for usage after an option error

void print_active_usage(FILE* out) {
  if (g_active != nullptr) {
    std::fprintf(out, "\n");
    print_command_help(*g_active, out);
  }
}

}  // namespace

const std::vector<Command>& commands() { return command_table(); }

const Command* find_command(const std::string& name) {
  for (const Command& c : command_table()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

void print_command_list(FILE* out) {
  std::fprintf(out, "meo %s: iterative motion editing from plain language\n\nusage: meo COMMAND [ARGUMENTS]\n\n",
               MEO_VERSION_STRING);
  std::fprintf(out, "commands:\n");
  size_t width = 7;  // "version"
  for (const Command& c : command_table()) width = std::max(width, std::strlen(c.name));
  for (const Command& c : command_table())
    std::fprintf(out, "  %-*s  %s\n", static_cast<int>(width), c.name, c.summary);
  std::fprintf(out, "  %-*s  %s\n", static_cast<int>(width), "help",
               "this list; meo help COMMAND: one command's options");
  std::fprintf(out, "  %-*s  %s\n\n", static_cast<int>(width), "version", "the version of meo");
  std::fprintf(out,
               "meo help COMMAND, meo COMMAND --help or meo COMMAND -h: that command's usage and options.\n"
               "Lengths are metres and time is seconds; edits are written on the clip's own rig.\n"
               "Documentation: README.md, docs/MEO_LANGUAGE.md, docs/NATURAL_LANGUAGE.md.\n");
}

void print_command_help(const Command& command, FILE* out) {
  std::fprintf(out, "meo %s: %s\n\n%s", command.name, command.summary, command.usage);
  if (command.more_help != nullptr) command.more_help(out);
}

bool wants_help(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) return true;
  }
  return false;
}

int usage_error(const char* name) {
  const Command* c = find_command(name);
  if (c != nullptr) std::fputs(c->usage, stderr);
  if (c != nullptr && c->more_help != nullptr) c->more_help(stderr);
  return 2;
}

int run_command(const Command& command, int argc, char** argv) {
  if (wants_help(argc, argv)) {
    print_command_help(command, stdout);
    return 0;
  }
  g_active = &command;
  set_option_error_hook(print_active_usage);
  // Warnings reach the user from the start (a bad MEO_LIMITS entry is logged when the limits are first
  // read); commands that show more (the LLM's progress) install their own sink.
  set_log_sink([](LogLevel level, const std::string& m) {
    if (level >= LogLevel::kWarning) std::fprintf(stderr, "meo: warning: %s\n", m.c_str());
  });
  return command.run(argc, argv);
}

}  // namespace meo::cli
