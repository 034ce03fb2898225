// meo chat IN.bvh [--context "..."]: an interactive, offline editing session. Each line is an
// instruction for the rule translator, or a command:
//   :history            the motions so far, what made each and what it was loaded from
//   :program [N]        the program that made motion N (default the latest)
//   :undo               the next motion is the one before the last edit; again: one further back
//   :save FILE [N]      write motion N (default the latest) on the clip's own rig
//   :render FILE [N]    filmstrip of motion N over motion_0
//   :strip FILE         every motion of the session, one row each
//   :playhead F         the frame "right here" / get_current_frame() refers to
//   :context TEXT       describe the motion ("a person kicks with the right leg")
//   :run PROGRAM_FILE   run an MEO program from a file
//   :quit
#include <cstdio>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "line_reader.hpp"
#include "render/filmstrip.hpp"
#include "session_setup.hpp"

namespace meo::cli {

namespace {

void help() {
  std::printf(
      "type an instruction (\"kick higher\", \"faster\", \"no, the other leg\", \"undo\"), or a command:\n"
      "  :history  :program [N]  :undo  :save FILE [N]  :render FILE [N]  :strip FILE  :playhead F\n"
      "  :context TEXT\n"
      "  :run PROGRAM_FILE  :help  :quit\n");
}

bool index_arg(std::istringstream& in, const Session& s, int* index) {
  std::string word;
  *index = s.motion_count() - 1;
  if (!(in >> word)) return true;
  const std::string name = word.rfind("motion_", 0) == 0 ? word.substr(7) : word;
  char* end = nullptr;
  const long v = std::strtol(name.c_str(), &end, 10);
  if (name.empty() || *end != '\0' || v < 0 || v >= s.motion_count()) {
    std::printf("no motion '%s': the session has motion_0 to motion_%d\n", word.c_str(), s.motion_count() - 1);
    return false;
  }
  *index = static_cast<int>(v);
  return true;
}

void history(const Session& s) {
  for (int i = 0; i < s.motion_count(); ++i) {
    const SessionEntry& e = s.entry(i);
    if (i == 0) {
      std::printf("motion_0  the source (%d frames)\n", e.motion.frame_count());
      continue;
    }
    if (e.dropped) {  // docs/LIMITS.md, "Session memory budget"
      std::printf("motion_%d  \"%s\" on motion_%d (frames dropped for the memory budget)\n", i, e.instruction.c_str(),
                  e.loaded_from);
      continue;
    }
    std::printf("motion_%d  \"%s\" on motion_%d (%d frames)%s\n", i, e.instruction.c_str(), e.loaded_from,
                e.motion.frame_count(), e.program.empty() ? ", a copy" : "");
  }
}

void render(const Session& s, const std::string& path, int index) {
  if (Status kept = s.check_kept(index, "show"); !kept.ok()) {
    std::printf("%s\n", kept.message().c_str());
    return;
  }
  render::FilmstripOptions o;
  const Motion& ref = s.motion(0);
  const Motion& m = s.motion(index);
  for (int i = 0; i < 8; ++i) o.frames.push_back(static_cast<int>(std::lround((ref.frame_count() - 1) * i / 7.0)));
  o.title = "motion_" + std::to_string(index) + (index > 0 ? ": " + s.entry(index).instruction : "");
  o.reference_label = "motion_0";
  o.overlay_label = "motion_" + std::to_string(index);
  const Status st = render::write_filmstrip_png(index > 0 ? &ref : nullptr, &m, o, path);
  if (st.ok()) {
    std::printf("wrote %s\n", path.c_str());
  } else {
    std::printf("%s\n", st.message().c_str());
  }
}

// :program [N]: the program that made motion N (default the latest).
void show_program(std::istringstream& in, const Session& s) {
  int index = 0;
  if (!index_arg(in, s, &index)) return;
  std::printf("%s", index == 0 ? "motion_0 is the source\n" : s.entry(index).program.c_str());
  if (index > 0 && s.entry(index).program.empty()) std::printf("a copy of motion_%d\n", s.entry(index).loaded_from);
}

// :save FILE [N] and :render FILE [N].
void save_or_render(const std::string& cmd, std::istringstream& in, Session& s) {
  std::string path;
  if (!(in >> path)) {
    std::printf("usage: :%s FILE [N]\n", cmd.c_str());
    return;
  }
  int index = 0;
  if (!index_arg(in, s, &index)) return;
  if (cmd == "render") {
    render(s, path, index);
  } else if (write_motion(s, index, path, false)) {
    std::printf("wrote %s (motion_%d)\n", path.c_str(), index);
  }
}

// :strip FILE: every motion of the session that still has its frames, one row each.
void strip(std::istringstream& in, const Session& s, const std::string& in_path) {
  std::string path;
  if (!(in >> path)) {
    std::printf("usage: :strip FILE\n");
    return;
  }
  std::vector<const Motion*> ms;
  std::vector<std::string> labels;
  for (int i = 0; i < s.motion_count(); ++i) {
    if (s.dropped(i)) continue;  // no frames left to draw (the memory budget)
    ms.push_back(&s.motion(i));
    labels.push_back("motion_" + std::to_string(i) + ": " +
                     (i == 0 ? std::string("the source") : "\"" + s.entry(i).instruction + "\""));
  }
  const std::string title =
      in_path.substr(in_path.find_last_of('/') == std::string::npos ? 0 : in_path.find_last_of('/') + 1) +
      ": the session, one row per motion (grey: motion_0)";
  const Status st = render::write_session_strip_png(ms, labels, title, 8, 150, path);
  std::printf("%s\n", st.ok() ? ("wrote " + path).c_str() : st.message().c_str());
}

// :playhead F: a frame of the latest motion.
void set_playhead(std::istringstream& in, Session& s) {
  std::string word;
  long long f = -1;
  const int last = s.motion(s.motion_count() - 1).frame_count() - 1;
  if (!(in >> word) || !parse_int(word, 0, last, &f)) {
    std::printf("usage: :playhead FRAME (a frame from 0 to %d%s)\n", last,
                word.empty() ? "" : (", not '" + word + "'").c_str());
    return;
  }
  s.set_playhead(static_cast<int>(f));
  std::printf("playhead at frame %lld\n", f);
}

// :context TEXT (the rest of the line, leading spaces dropped).
void set_context(std::istringstream& in, std::string* context) {
  std::getline(in, *context);
  *context = context->substr(context->find_first_not_of(' ') == std::string::npos ? context->size()
                                                                                  : context->find_first_not_of(' '));
  std::printf("context: %s\n", context->empty() ? "(none)" : context->c_str());
}

// :run PROGRAM_FILE
void run_file(std::istringstream& in, Session& s) {
  std::string path;
  in >> path;
  if (path.empty()) {
    std::printf("usage: :run PROGRAM_FILE\n");
    return;
  }
  auto text = read_program(path);
  if (!text) {
    std::printf("%s\n", text.status().message().c_str());
    return;
  }
  auto r = s.run(*text, ":run " + path);
  if (r.ok()) {
    print_summary(*r);
  } else {
    std::printf("%s\n", r.status().message().c_str());
  }
}

// One ':' command line (without its ':'); false for :quit.
bool command(const std::string& text, Session& s, const std::string& in_path, std::string* context) {
  std::istringstream in(text);
  std::string cmd;
  in >> cmd;
  if (cmd == "quit" || cmd == "q" || cmd == "exit") return false;
  if (cmd == "help") {
    help();
  } else if (cmd == "history") {
    history(s);
  } else if (cmd == "program") {
    show_program(in, s);
  } else if (cmd == "undo") {
    // Each :undo steps one edit further back (Session::undo_target).
    auto r = s.undo();
    std::printf("%s\n", r.ok() ? (r->save + " = " + r->load).c_str() : r.status().message().c_str());
  } else if (cmd == "save" || cmd == "render") {
    save_or_render(cmd, in, s);
  } else if (cmd == "strip") {
    strip(in, s, in_path);
  } else if (cmd == "playhead") {
    set_playhead(in, s);
  } else if (cmd == "context") {
    set_context(in, context);
  } else if (cmd == "run") {
    run_file(in, s);
  } else {
    std::printf("unknown command ':%s'\n", cmd.c_str());
    help();
  }
  return true;
}

// An instruction: translated and run, its program (unless quiet) and summary printed.
void instruction(const std::string& line, Session& s, Translator& translator, const std::string& context, bool quiet) {
  auto r = s.edit(line, translator, context);
  if (!r.ok()) {
    std::printf("%s\n", edit_failure_text(r.status()).c_str());
    return;
  }
  const SessionEntry& e = s.entry(s.motion_count() - 1);
  if (e.program.empty()) {
    std::printf("%s: %s\n", r->save.c_str(), e.reading.c_str());
    return;
  }
  if (!quiet) {
    if (!e.reading.empty()) std::printf("(%s)\n", e.reading.c_str());
    std::printf("%s", e.program.c_str());
  }
  print_summary(*r);
}

}  // namespace

int cmd_chat(int argc, char** argv) {
  Args args;
  std::vector<std::string> valued = session_options();
  valued.push_back("context");
  valued.insert(valued.end(), translator_options().begin(), translator_options().end());
  if (!parse_args(argc, argv, {"quiet", "llm"}, valued, &args)) return 2;
  if (args.positional.size() != 1) {
    return usage_error("chat");
  }
  auto session = open_session(args.positional[0], args);
  if (!session) return 1;
  std::string context = args.get("context");
  auto translator = make_translator(args);
  if (!translator) return 2;
  std::printf("meo chat: %s, %d frames at %g fps (motion_0). %s. :help for commands.\n", args.positional[0].c_str(),
              session->motion(0).frame_count(), session->motion(0).fps(),
              args.has("llm") ? "LLM translator" : "Offline rule translator");
  std::string line;
  LineReader reader;  // line editing and history on a terminal
  while (true) {
    if (!reader.read("> ", &line)) break;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first);
    if (line[0] == ':') {
      if (!command(line.substr(1), *session, args.positional[0], &context)) break;
      continue;
    }
    instruction(line, *session, *translator, context, args.has("quiet"));
  }
  std::printf("\n");
  return 0;
}

}  // namespace meo::cli
