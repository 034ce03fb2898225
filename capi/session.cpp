// C shims over meo::Session, the program parser and the motion queries.
#include "meo/core/session/session.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "capi_internal.hpp"
#include "meo/core/engine/edit_report.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/program/program_json.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/diffusion/infiller_choice.hpp"
#include "meo/llm/rule_translator.hpp"

struct meo_session {
  meo::Session session;
  // The default translator of meo_session_edit_text (session options version 3); null: rules.
  std::shared_ptr<const meo::capi::TranslatorConfig> translator;
};

namespace {

using meo::capi::copy_string;
using meo::capi::guarded;
using meo::capi::null_argument;
using meo::capi::set_error;
using meo::capi::to_c;

// The size of each version of the option structs (0: not a version this libmeo knows): an older
// caller's struct ends before the later fields.
size_t session_options_size(unsigned int version) {
  switch (version) {
    case 1:
      return offsetof(meo_session_options, infiller);
    case 2:
      return offsetof(meo_session_options, model);
    case 3:
      return sizeof(meo_session_options);
    default:
      return 0;
  }
}

size_t edit_options_size(unsigned int version) {
  switch (version) {
    case 1:
      return offsetof(meo_edit_options, translator_handle);
    case 2:
      return offsetof(meo_edit_options, llm_max_tries);
    case 3:
      return offsetof(meo_edit_options, from);
    case 4:
      return sizeof(meo_edit_options);
    default:
      return 0;
  }
}

meo_status check_index(const char* fn, const meo_session* s, int32_t index, int32_t first = 0) {
  if (index < first || index >= s->session.motion_count()) {
    set_error(std::string(fn) + ": motion_" + std::to_string(index) + " is not available (the session has motion_" +
              std::to_string(first) + " to motion_" + std::to_string(s->session.motion_count() - 1) + ")");
    return MEO_ERROR_OUT_OF_RANGE;
  }
  return MEO_OK;
}

// The frames of motion `index` are kept (not dropped for the session's memory budget, docs/LIMITS.md).
meo_status check_kept(const char* fn, const meo_session* s, int32_t index) {
  const meo::Status st = s->session.check_kept(index, fn);
  if (st.ok()) return MEO_OK;
  set_error(st.message());
  return MEO_ERROR_OUT_OF_RANGE;
}

}  // namespace

extern "C" {

MEO_API meo_status meo_session_options_init(meo_session_options* opts, unsigned int version) {
  if (opts == nullptr) return null_argument("meo_session_options_init", "opts");
  const size_t size = session_options_size(version);
  if (size == 0) {
    set_error("meo_session_options_init: options version " + std::to_string(version) + " is not supported");
    return MEO_ERROR_UNSUPPORTED;
  }
  const meo_session_options defaults = MEO_SESSION_OPTIONS_INIT;
  // An older caller's struct ends before the later fields: write only what it allocated.
  std::memcpy(opts, &defaults, size);
  opts->version = version;
  return MEO_OK;
}

MEO_API meo_status meo_session_create(meo_session** out, const meo_motion* motion, const meo_session_options* opts) {
  return guarded("meo_session_create", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_session_create", "out");
    *out = nullptr;
    if (motion == nullptr) return null_argument("meo_session_create", "motion");
    meo_session_options o = MEO_SESSION_OPTIONS_INIT;
    if (opts != nullptr) {
      const size_t size = session_options_size(opts->version);
      if (size == 0) {
        set_error("meo_session_create: options version " + std::to_string(opts->version) + " is not supported");
        return MEO_ERROR_UNSUPPORTED;
      }
      // Copy only the fields of the caller's version; the later ones keep their defaults.
      std::memcpy(&o, opts, size);
      o.version = MEO_SESSION_OPTIONS_VERSION;
    }
    if (meo::Status w = meo::check_window_seconds(o.window_seconds); !w.ok()) {
      return to_c(meo::Status(w.code(), "meo_session_create: " + w.message()));
    }
    const std::string kind = o.infiller ? o.infiller : "auto";
    meo::capi::point_modules_at_library();
    auto infiller = o.model != nullptr
                        ? meo::diffusion::make_model_infiller(kind, o.model->model, o.diffusion_steps)
                        : meo::diffusion::make_infiller(
                              kind, o.model_dir ? o.model_dir : meo::capi::default_model_dir(), o.diffusion_steps);
    if (!infiller.ok()) {
      return to_c(meo::Status(infiller.status().code(), "meo_session_create: " + infiller.status().message()));
    }
    std::optional<meo::Session> s;
    // Canonical: made by meo_motion_retarget, or a saved canonical body (all 22 names in order).
    const bool canonical =
        motion->binding.has_value() || meo::canonical::is_canonical_skeleton(motion->motion.skeleton());
    if (canonical) {
      auto c = meo::Session::from_canonical(motion->motion, motion->binding ? motion->binding->body_height : 0.0);
      if (!c) return to_c(c.status());
      s = std::move(c).value();
    } else {
      meo::RetargetOptions ro;
      std::optional<meo::RigMap> map;
      if (meo_status st = meo::capi::rig_map_option(o.rig, o.rig_map_path, &map); st != MEO_OK) return st;
      if (map) ro.rig_map = &*map;
      auto c = meo::Session::from_source(motion->motion, ro);
      if (!c) return to_c(c.status());
      s = std::move(c).value();
    }
    s->engine_options().window_seconds = o.window_seconds;
    s->engine_options().foot_cleanup = o.foot_cleanup != 0;
    s->engine_options().preserve_extrema = o.preserve_extrema != 0;
    s->set_infiller(std::move(infiller).value());
    *out = new meo_session{std::move(*s), o.translator ? o.translator->config : nullptr};
    return MEO_OK;
  });
}

MEO_API void meo_session_free(meo_session* session) { delete session; }

MEO_API int32_t meo_session_motion_count(const meo_session* session) {
  return session ? session->session.motion_count() : 0;
}

MEO_API meo_status meo_session_set_playhead(meo_session* session, int32_t frame) {
  if (session == nullptr) return null_argument("meo_session_set_playhead", "session");
  if (frame < 0) {
    set_error("meo_session_set_playhead: frame must not be negative, got " + std::to_string(frame));
    return MEO_ERROR_INVALID_ARGUMENT;
  }
  meo::capi::clear_error();
  session->session.set_playhead(frame);
  return MEO_OK;
}

MEO_API meo_status meo_session_run(int32_t* out_index, meo_session* session, const char* program,
                                   const char* instruction) {
  return guarded("meo_session_run", [&]() -> meo_status {
    if (session == nullptr) return null_argument("meo_session_run", "session");
    if (program == nullptr) return null_argument("meo_session_run", "program");
    auto r = session->session.run(program, instruction ? instruction : "");
    if (!r) return to_c(r.status());
    if (out_index) *out_index = session->session.motion_count() - 1;
    return MEO_OK;
  });
}

MEO_API meo_status meo_edit_options_init(meo_edit_options* opts, unsigned int version) {
  if (opts == nullptr) return null_argument("meo_edit_options_init", "opts");
  const size_t size = edit_options_size(version);
  if (size == 0) {
    set_error("meo_edit_options_init: options version " + std::to_string(version) + " is not supported");
    return MEO_ERROR_UNSUPPORTED;
  }
  meo_edit_options defaults = MEO_EDIT_OPTIONS_INIT;
  if (version < 3) {
    // An older caller gets the defaults of its own version: the rule translator, 0.2, 60 s, 180 s
    // (docs/C_API.md, "LLM settings").
    defaults.translator = "rules";
    defaults.llm_temperature = 0.2;
    defaults.llm_timeout_seconds = 60.0;
    defaults.llm_deadline_seconds = 180.0;
  }
  std::memcpy(opts, &defaults, size);
  opts->version = version;
  return MEO_OK;
}

MEO_API meo_status meo_session_edit_text(int32_t* out_index, meo_session* session, const char* instruction,
                                         const char* context, const meo_edit_options* opts) {
  return guarded("meo_session_edit_text", [&]() -> meo_status {
    if (session == nullptr) return null_argument("meo_session_edit_text", "session");
    if (instruction == nullptr) return null_argument("meo_session_edit_text", "instruction");
    meo_edit_options o = MEO_EDIT_OPTIONS_INIT;
    if (opts != nullptr) {
      const size_t size = edit_options_size(opts->version);
      if (size == 0) {
        set_error("meo_session_edit_text: options version " + std::to_string(opts->version) + " is not supported");
        return MEO_ERROR_UNSUPPORTED;
      }
      std::memcpy(&o, opts, size);  // the later versions' fields keep their defaults
    }
    // Which translator: the handle; else the named one of `opts`; else the session's default; else
    // the rule translator.
    std::shared_ptr<const meo::capi::TranslatorConfig> config;
    if (o.translator_handle != nullptr) {
      config = o.translator_handle->config;
    } else if (o.translator == nullptr) {
      config = session->translator;  // NULL (the INIT value): the session's default
    }
    std::string which = config ? config->kind : (o.translator ? o.translator : "rules");
    std::unique_ptr<meo::Translator> translator;
    if (which == "rules") {
      translator = std::make_unique<meo::llm::RuleTranslator>();
    } else if (which == "llm") {
      meo::capi::point_modules_at_library();
      auto c = config ? meo::Expected<meo::llm::ChatOptions>(config->chat)
                      : meo::llm::llm_chat_options(meo::capi::llm_settings(o, o.version >= 3));
      if (!c.ok()) return to_c(meo::Status(c.status().code(), "meo_session_edit_text: " + c.status().message()));
      if (o.cancel) {
        const meo_cancel_fn fn = o.cancel;
        void* user = o.cancel_user_data;
        c->cancelled = [fn, user] { return fn(user) != 0; };
      }
      auto made = meo::llm::make_llm_translator(std::move(c).value());
      if (!made.ok())
        return to_c(meo::Status(made.status().code(), "meo_session_edit_text: " + made.status().message()));
      translator = std::move(made).value();
    } else {
      set_error("meo_session_edit_text: translator \"" + which + "\" is not one of \"rules\" or \"llm\"");
      return MEO_ERROR_INVALID_ARGUMENT;
    }
    if (o.from != -1) {
      if (meo_status st = check_kept("meo_session_edit_text", session, o.from); st != MEO_OK) return st;
    }
    auto r = session->session.edit(instruction, *translator, context ? context : "", o.from);
    if (!r && r.status().code() == meo::StatusCode::kQuestion && opts != nullptr && opts->version < 3) {
      // Callers of the older versions never knew MEO_QUESTION: they get the invalid-argument status
      // they had, with the question in the message.
      return to_c(meo::InvalidArgument(r.status().message()));
    }
    if (!r) return to_c(r.status());
    if (out_index) *out_index = session->session.motion_count() - 1;
    return MEO_OK;
  });
}

MEO_API meo_status meo_session_motion(meo_motion** out, const meo_session* session, int32_t index, int on_source_rig) {
  return guarded("meo_session_motion", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_session_motion", "out");
    *out = nullptr;
    if (session == nullptr) return null_argument("meo_session_motion", "session");
    if (meo_status st = check_index("meo_session_motion", session, index); st != MEO_OK) return st;
    if (meo_status st = check_kept("meo_session_motion", session, index); st != MEO_OK) return st;
    if (on_source_rig && session->session.has_source_rig()) {
      auto m = session->session.motion_on_source_rig(index);
      if (!m) return to_c(m.status());
      *out = new meo_motion{std::move(m).value(), std::nullopt};
    } else {
      *out = new meo_motion{session->session.motion(index), std::nullopt};
    }
    return MEO_OK;
  });
}

MEO_API meo_status meo_session_report_json(char** out, const meo_session* session, int32_t index) {
  return guarded("meo_session_report_json", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_session_report_json", "out");
    *out = nullptr;
    if (session == nullptr) return null_argument("meo_session_report_json", "session");
    if (meo_status st = check_index("meo_session_report_json", session, index, 1); st != MEO_OK) return st;
    return copy_string(out, meo::report_to_json(*session->session.entry(index).report));
  });
}

MEO_API meo_status meo_session_program(char** out, const meo_session* session, int32_t index) {
  return guarded("meo_session_program", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_session_program", "out");
    *out = nullptr;
    if (session == nullptr) return null_argument("meo_session_program", "session");
    if (meo_status st = check_index("meo_session_program", session, index, 1); st != MEO_OK) return st;
    return copy_string(out, session->session.entry(index).program);
  });
}

MEO_API meo_status meo_session_query(int32_t* out_frame, const meo_session* session, int32_t index, const char* joint,
                                     const char* moment, int is_verb) {
  return guarded("meo_session_query", [&]() -> meo_status {
    if (out_frame == nullptr) return null_argument("meo_session_query", "out_frame");
    if (session == nullptr) return null_argument("meo_session_query", "session");
    if (joint == nullptr) return null_argument("meo_session_query", "joint");
    if (moment == nullptr) return null_argument("meo_session_query", "moment");
    if (meo_status st = check_index("meo_session_query", session, index); st != MEO_OK) return st;
    if (meo_status st = check_kept("meo_session_query", session, index); st != MEO_OK) return st;
    const int j = meo::program::canonical_joint(joint);
    if (j < 0) {
      set_error(std::string("meo_session_query: \"") + joint + "\" is not a joint; joints are " +
                meo::program::join_words(meo::program::joint_names()));
      return MEO_ERROR_INVALID_ARGUMENT;
    }
    if (!meo::program::contains(meo::program::joint_moments(), moment)) {
      set_error(std::string("meo_session_query: \"") + moment + "\" is not a moment; moments are " +
                meo::program::join_words(meo::program::joint_moments()));
      return MEO_ERROR_INVALID_ARGUMENT;
    }
    const meo::MotionAnalysis a(session->session.motion(index), session->session.body_height());
    auto f = a.moment_frame(j, moment);
    if (!f) return to_c(f.status());
    *out_frame = is_verb ? a.next_significant_extremum(j, *f) : *f;
    return MEO_OK;
  });
}

MEO_API meo_status meo_session_contacts(int32_t* out_pairs, size_t capacity, int32_t* out_count,
                                        const meo_session* session, int32_t index, const char* foot) {
  return guarded("meo_session_contacts", [&]() -> meo_status {
    if (out_count == nullptr) return null_argument("meo_session_contacts", "out_count");
    if (session == nullptr) return null_argument("meo_session_contacts", "session");
    if (foot == nullptr) return null_argument("meo_session_contacts", "foot");
    if (capacity > 0 && out_pairs == nullptr) return null_argument("meo_session_contacts", "out_pairs");
    if (meo_status st = check_index("meo_session_contacts", session, index); st != MEO_OK) return st;
    if (meo_status st = check_kept("meo_session_contacts", session, index); st != MEO_OK) return st;
    const std::string f = foot;
    if (f != "left_foot" && f != "right_foot") {
      set_error("meo_session_contacts: foot must be \"left_foot\" or \"right_foot\", got \"" + f + "\"");
      return MEO_ERROR_INVALID_ARGUMENT;
    }
    const meo::MotionAnalysis a(session->session.motion(index), session->session.body_height());
    const auto runs = a.contact_runs(f == "left_foot" ? meo::canonical::kLeftAnkle : meo::canonical::kRightAnkle);
    *out_count = static_cast<int32_t>(runs.size());
    for (size_t i = 0; i < runs.size() && 2 * i + 1 < capacity; ++i) {
      out_pairs[2 * i] = runs[i].first;
      out_pairs[2 * i + 1] = runs[i].last;
    }
    if (2 * runs.size() > capacity) {
      set_error("meo_session_contacts: " + std::to_string(runs.size()) + " runs need " +
                std::to_string(2 * runs.size()) + " values; capacity is " + std::to_string(capacity));
      return MEO_ERROR_OUT_OF_RANGE;
    }
    return MEO_OK;
  });
}

MEO_API meo_status meo_session_source_times(double* out_times, size_t capacity, int32_t* out_count,
                                            const meo_session* session, int32_t index) {
  static const char* kFn = "meo_session_source_times";
  return guarded(kFn, [&]() -> meo_status {
    if (out_count == nullptr) return null_argument(kFn, "out_count");
    *out_count = 0;
    if (session == nullptr) return null_argument(kFn, "session");
    if (capacity > 0 && out_times == nullptr) return null_argument(kFn, "out_times");
    if (meo_status st = check_index(kFn, session, index); st != MEO_OK) return st;
    if (meo_status st = check_kept(kFn, session, index); st != MEO_OK) return st;
    const std::vector<double>& times = session->session.entry(index).source_times;
    *out_count = static_cast<int32_t>(times.size());
    if (times.size() > capacity) {
      set_error(std::string(kFn) + ": motion_" + std::to_string(index) + " has " + std::to_string(times.size()) +
                " frames; capacity is " + std::to_string(capacity));
      return MEO_ERROR_OUT_OF_RANGE;
    }
    std::copy(times.begin(), times.end(), out_times);
    return MEO_OK;
  });
}

MEO_API meo_status meo_program_normalize(char** out, const char* program, int as_json) {
  return guarded("meo_program_normalize", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_program_normalize", "out");
    *out = nullptr;
    if (program == nullptr) return null_argument("meo_program_normalize", "program");
    auto p = meo::program::parse_any(program);
    if (!p) return to_c(p.status());
    return copy_string(out, as_json ? meo::program::program_to_json(*p) : meo::program::print_program(*p));
  });
}

}  // extern "C"
