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
      std::istringstream in(line.substr(1));
      std::string cmd;
      in >> cmd;
      int index = 0;
      if (cmd == "quit" || cmd == "q" || cmd == "exit") break;
      if (cmd == "help") {
        help();
      } else if (cmd == "history") {
        history(*session);
      } else if (cmd == "program") {
        if (!index_arg(in, *session, &index)) continue;
        std::printf("%s", index == 0 ? "motion_0 is the source\n" : session->entry(index).program.c_str());
        if (index > 0 && session->entry(index).program.empty())
          std::printf("a copy of motion_%d\n", session->entry(index).loaded_from);
      } else if (cmd == "undo") {
        // Each :undo steps one edit further back (Session::undo_target).
        auto r = session->undo();
        std::printf("%s\n", r.ok() ? (r->save + " = " + r->load).c_str() : r.status().message().c_str());
      } else if (cmd == "save" || cmd == "render") {
        std::string path;
        if (!(in >> path)) {
          std::printf("usage: :%s FILE [N]\n", cmd.c_str());
          continue;
        }
        if (!index_arg(in, *session, &index)) continue;
        if (cmd == "render") {
          render(*session, path, index);
        } else if (write_motion(*session, index, path, false)) {
          std::printf("wrote %s (motion_%d)\n", path.c_str(), index);
        }
      } else if (cmd == "strip") {
        std::string path;
        if (!(in >> path)) {
          std::printf("usage: :strip FILE\n");
          continue;
        }
        std::vector<const Motion*> ms;
        std::vector<std::string> labels;
        for (int i = 0; i < session->motion_count(); ++i) {
          if (session->dropped(i)) continue;  // no frames left to draw (the memory budget)
          ms.push_back(&session->motion(i));
          labels.push_back("motion_" + std::to_string(i) + ": " +
                           (i == 0 ? std::string("the source") : "\"" + session->entry(i).instruction + "\""));
        }
        const std::string& in_path = args.positional[0];
        const std::string title =
            in_path.substr(in_path.find_last_of('/') == std::string::npos ? 0 : in_path.find_last_of('/') + 1) +
            ": the session, one row per motion (grey: motion_0)";
        const Status st = render::write_session_strip_png(ms, labels, title, 8, 150, path);
        std::printf("%s\n", st.ok() ? ("wrote " + path).c_str() : st.message().c_str());
      } else if (cmd == "playhead") {
        std::string word;
        long long f = -1;
        const int last = session->motion(session->motion_count() - 1).frame_count() - 1;
        if (!(in >> word) || !parse_int(word, 0, last, &f)) {
          std::printf("usage: :playhead FRAME (a frame from 0 to %d%s)\n", last,
                      word.empty() ? "" : (", not '" + word + "'").c_str());
          continue;
        }
        session->set_playhead(static_cast<int>(f));
        std::printf("playhead at frame %lld\n", f);
      } else if (cmd == "context") {
        std::getline(in, context);
        context = context.substr(context.find_first_not_of(' ') == std::string::npos ? context.size()
                                                                                     : context.find_first_not_of(' '));
        std::printf("context: %s\n", context.empty() ? "(none)" : context.c_str());
      } else if (cmd == "run") {
        std::string path;
        in >> path;
        if (path.empty()) {
          std::printf("usage: :run PROGRAM_FILE\n");
          continue;
        }
        auto text = read_program(path);
        if (!text) {
          std::printf("%s\n", text.status().message().c_str());
          continue;
        }
        auto r = session->run(*text, ":run " + path);
        if (r.ok()) {
          print_summary(*r);
        } else {
          std::printf("%s\n", r.status().message().c_str());
        }
      } else {
        std::printf("unknown command ':%s'\n", cmd.c_str());
        help();
      }
      continue;
    }
    auto r = session->edit(line, *translator, context);
    if (!r.ok()) {
      std::printf("%s\n", edit_failure_text(r.status()).c_str());
      continue;
    }
    const SessionEntry& e = session->entry(session->motion_count() - 1);
    if (e.program.empty()) {
      std::printf("%s: %s\n", r->save.c_str(), e.reading.c_str());
      continue;
    }
    if (!args.has("quiet")) {
      if (!e.reading.empty()) std::printf("(%s)\n", e.reading.c_str());
      std::printf("%s", e.program.c_str());
    }
    print_summary(*r);
  }
  std::printf("\n");
  return 0;
}

}  // namespace meo::cli
