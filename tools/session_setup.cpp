#include "session_setup.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/io/file_output.hpp"
#include "meo/core/log.hpp"
#include "meo/diffusion/infiller_choice.hpp"
#include "meo/llm/llm_module.hpp"
#include "meo/llm/llm_settings.hpp"
#include "meo/llm/rule_translator.hpp"

namespace meo::cli {

const std::vector<std::string>& session_options() {
  static const std::vector<std::string> names = {"input-fps", "units",  "rig",        "start",     "end",
                                                 "playhead",  "window", "infiller",   "model-dir", "steps",
                                                 "animation", "skin",   "sample-fps", "template"};
  return names;
}

std::shared_ptr<Infiller> make_infiller(const Args& args) {
  // Warnings (the spline standing in for a model that did not load) reach the user.
  set_log_sink([](LogLevel level, const std::string& m) {
    if (level >= LogLevel::kWarning) std::fprintf(stderr, "meo: warning: %s\n", m.c_str());
  });
  int steps = 0;  // 0: the model's own count
  if (!int_option(args, "steps", 0, 1000, &steps)) return nullptr;
  auto made =
      diffusion::make_infiller(args.has("infiller") ? args.get("infiller") : "auto", args.get("model-dir"), steps);
  if (!made.ok()) {
    std::fprintf(stderr, "meo: %s\n", made.status().message().c_str());
    return nullptr;
  }
  return *made;
}

std::optional<Session> open_session(const std::string& path, const Args& args) {
  MotionReadOptions ro;
  if (!read_options(args, &ro)) return std::nullopt;
  Motion source;
  if (!load_motion(path, ro, &source)) return std::nullopt;
  if (!trim_option(args, &source)) return std::nullopt;
  RetargetOptions opts;
  std::optional<RigMap> map;
  if (!rig_option(args, &map)) return std::nullopt;
  if (map) opts.rig_map = &*map;
  auto session = Session::from_source(source, opts);
  if (!session.ok()) {
    std::fprintf(stderr, "meo: %s\n", session.status().message().c_str());
    return std::nullopt;
  }
  // The playhead is a frame of the (trimmed) clip: past its end is an error, not a clamp.
  int playhead = 0;
  double window = 0.75;
  if (!int_option(args, "playhead", 0, session->motion(0).frame_count() - 1, &playhead)) return std::nullopt;
  if (!number_option(args, "window", &window)) return std::nullopt;
  if (!check_window_seconds(window).ok()) {
    std::fprintf(stderr, "meo: --window must be between 0 and 10 seconds, got '%s'\n", args.get("window").c_str());
    return std::nullopt;
  }
  session->set_playhead(playhead);
  session->engine_options().window_seconds = window;
  auto infiller = make_infiller(args);
  if (!infiller) return std::nullopt;
  session->set_infiller(std::move(infiller));
  return std::move(session).value();
}

Expected<std::string> motion_text(const Session& session, int index, bool canonical) {
  if (Status kept = session.check_kept(index, "write"); !kept.ok()) return kept;
  Expected<Motion> out = canonical ? Expected<Motion>(session.motion(index)) : session.motion_on_source_rig(index);
  if (!out.ok()) return out.status();
  return write_bvh_string(*out);
}

Expected<std::string> motion_bytes(const Session& session, int index, bool canonical, const std::string& path,
                                   const std::string& template_path) {
  if (Status kept = session.check_kept(index, "write"); !kept.ok()) return kept;
  Expected<Motion> out = canonical ? Expected<Motion>(session.motion(index)) : session.motion_on_source_rig(index);
  if (!out.ok()) return out.status();
  MotionWriteOptions o;
  o.template_path = template_path;
  return write_motion_bytes(*out, path, o);
}

bool write_motion(const Session& session, int index, const std::string& path, bool canonical) {
  auto text = motion_bytes(session, index, canonical, path, "");
  const Status s = text.ok() ? write_file_atomic(path, *text) : text.status();
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return false;
  }
  return true;
}

const std::vector<std::string>& translator_options() {
  static const std::vector<std::string> names = {"llm-url",   "llm-model",      "llm-temperature", "llm-timeout",
                                                 "llm-tries", "llm-max-tokens", "llm-seed",        "llm-structured"};
  return names;
}

namespace {

// A number option of --llm (docs/NATURAL_LANGUAGE.md, "The LLM translator"); false after printing why.
bool number_option(const Args& args, const char* name, double min, double* out) {
  if (!args.has(name)) return true;
  const std::string v = args.get(name);
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d) || d < min) {
    std::fprintf(stderr, "meo: --%s needs a number of at least %g, got \"%s\"\n", name, min, v.c_str());
    return false;
  }
  *out = d;
  return true;
}

}  // namespace

std::unique_ptr<Translator> make_translator(const Args& args) {
  if (!args.has("llm")) return std::make_unique<llm::RuleTranslator>();
  // Over the environment (MEO_LLM_TEMPERATURE, MEO_LLM_TIMEOUT, MEO_LLM_TRIES, ...): 0 is a temperature.
  double temperature = -1, timeout = -1, tries = -1, max_tokens = -1, seed = -1;
  if (!number_option(args, "llm-temperature", 0, &temperature) ||
      !number_option(args, "llm-timeout", 0.001, &timeout) || !number_option(args, "llm-tries", 1, &tries) ||
      !number_option(args, "llm-max-tokens", 1, &max_tokens) || !number_option(args, "llm-seed", 0, &seed)) {
    return nullptr;
  }
  llm::LlmSettings s;
  if (args.has("llm-url")) s.base_url = args.get("llm-url");
  if (args.has("llm-model")) s.model = args.get("llm-model");
  if (temperature >= 0) s.temperature = temperature;
  if (timeout > 0) s.timeout_seconds = timeout;
  if (tries >= 1) s.max_tries = static_cast<int>(tries);
  if (max_tokens >= 1) s.max_tokens = static_cast<int>(max_tokens);
  if (seed >= 0) s.seed = static_cast<long long>(seed);
  if (args.has("llm-structured")) s.structured = args.get("llm-structured");
  // The same reading and checks as the C ABI's (meo/llm/llm_settings.hpp), in the options' names.
  llm::LlmSettingNames names;
  names.base_url = "--llm-url";
  names.model = "--llm-model";
  names.temperature = "--llm-temperature";
  names.timeout = "--llm-timeout";
  names.deadline = "MEO_LLM_DEADLINE";
  names.tries = "--llm-tries";
  names.max_tokens = "--llm-max-tokens";
  names.seed = "--llm-seed";
  names.structured = "--llm-structured";
  // The LLM client is a module (libmeo_llm.so in ../lib), loaded only for --llm.
  auto o = llm::llm_chat_options(s, names);
  Expected<std::unique_ptr<Translator>> made = o.status();
  if (o.ok()) made = llm::make_llm_translator(std::move(o).value());
  if (!made.ok()) {
    std::fprintf(stderr, "meo: --llm: %s\n", made.status().message().c_str());
    return nullptr;
  }
  set_log_sink([](LogLevel level, const std::string& m) {
    if (level >= LogLevel::kInfo) std::fprintf(stderr, "meo: %s\n", m.c_str());
  });
  return std::move(made).value();
}

std::string edit_failure_text(const Status& status) {
  if (status.code() != StatusCode::kQuestion) return status.message();
  return "the model asks: " + status.message() + "\n(nothing was changed; answer with a clearer instruction)";
}

int finish_edit(const Session& session, const EditReport& report, const Args& args, bool show_program) {
  const int last = session.motion_count() - 1;
  // The motion and the report together or neither (include/meo/core/io/file_output.hpp): both are
  // written to temporaries first, so a report folder that does not exist leaves OUT.bvh untouched.
  auto text = motion_bytes(session, last, args.has("canonical"), args.get("output"), args.get("template"));
  if (!text.ok()) {
    std::fprintf(stderr, "meo: %s\n", text.status().message().c_str());
    return 1;
  }
  OutputBatch batch;
  Status s = batch.add(args.get("output"), *text);
  if (s.ok() && args.has("report")) s = batch.add(args.get("report"), report_to_json(report) + "\n");
  if (s.ok()) s = batch.commit();
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s (nothing was written)\n", s.message().c_str());
    return 1;
  }
  if (!args.has("quiet")) {
    const SessionEntry& e = session.entry(last);
    if (show_program && !e.reading.empty()) std::printf("(%s)\n", e.reading.c_str());
    if (show_program) std::printf("%s\n", e.program.c_str());
    print_summary(report);
  }
  std::printf("wrote %s (%d frames)\n", args.get("output").c_str(), report.frames_out);
  return 0;
}

bool write_report(const EditReport& report, const std::string& path) {
  const Status s = write_file_atomic(path, report_to_json(report) + "\n");
  if (!s.ok()) {
    std::fprintf(stderr, "meo: cannot write report: %s\n", s.message().c_str());
    return false;
  }
  return true;
}

}  // namespace meo::cli
