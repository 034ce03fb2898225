/*
 * meo: editing sessions (run MEO programs, keep the motion stack, query the motion).
 *
 * A session starts from one motion (motion_0) and keeps every result: a program loads any earlier
 * motion ("motion_N") and its result is always saved as the next index, so undo, corrections and
 * branches are programs that load an earlier motion. A failed run leaves the session unchanged.
 *
 * Memory budget (docs/LIMITS.md, "Session memory budget"): a session keeps at most the process-wide
 * "session_bytes" limit (256 MiB by default; meo_limit_set("session_bytes", ...) or
 * MEO_LIMITS=session_bytes=... changes it, 0 removes it). An edit that would pass it drops the frames
 * of the oldest motions first (never motion_0, the motion the edit loaded, or the result; the
 * result's report lists them in "warnings"); indices never change, and a dropped motion's report and
 * program stay readable, while meo_session_motion, _query, _contacts, _source_times, a program that
 * loads it and an undo to it fail with MEO_ERROR_OUT_OF_RANGE saying it was dropped for the budget.
 * An edit that cannot fit even then is refused (MEO_ERROR_OUT_OF_RANGE) and changes nothing.
 * Programs are the Python subset of docs/MEO_LANGUAGE.md or its JSON form; they are data, never
 * executed.
 *
 * Thread safety: a meo_session is not thread-safe; use each session from one thread at a time.
 * Different sessions may be used from different threads at once.
 */
#ifndef MEO_SESSION_H
#define MEO_SESSION_H

#include "meo_common.h"
#include "meo_model.h"
#include "meo_motion.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct meo_session meo_session;

#define MEO_SESSION_OPTIONS_VERSION 3

typedef struct meo_session_options {
  unsigned int version; /* MEO_SESSION_OPTIONS_VERSION */
  /* Rig of the source motion, as in meo_retarget_options (NULL: detect). */
  const char* rig;
  const char* rig_map_path;
  /* Transition length on each side of an edit, seconds (default 0.75). */
  double window_seconds;
  /* Non-zero: re-plant feet that were planted in the source (default 1). */
  int foot_cleanup;
  /* Non-zero: keep significant hand and foot extrema outside the edit (default 1). */
  int preserve_extrema;
  /* Version 2. The infill (docs/DIFFUSION.md): "auto" (NULL, the default: the spline infill, which
   * the learned infill does not beat on gaps with the truth known, docs/BENCHMARKS.md
   * "In-betweening"; no model is loaded), "diffusion" (the model must load, once per process:
   * meo_session_create fails with its error) or "spline". */
  const char* infiller;
  /* Version 2. The model folder (root.pt/.json, body.pt/.json); NULL: $MEO_MODEL_DIR, then the
   * installed share/meo/models, then the source tree's models/. */
  const char* model_dir;
  /* Version 2. DDIM steps per model; 0: the default (10). */
  int diffusion_steps;
  /* Version 3. A loaded model (meo_model_load) the session uses instead of `model_dir`; the session
   * keeps its own reference (the caller may free its handle at once). NULL: load from model_dir as
   * above (once per process and folder). */
  const meo_model* model;
  /* Version 3. The session's default translator for meo_session_edit_text (the session keeps a
   * reference); NULL: the rule translator. */
  const meo_translator* translator;
} meo_session_options;

#define MEO_SESSION_OPTIONS_INIT \
  { MEO_SESSION_OPTIONS_VERSION, NULL, NULL, 0.75, 1, 1, NULL, NULL, 0, NULL, NULL }

MEO_API meo_status meo_session_options_init(meo_session_options* opts, unsigned int version);

/* Starts a session on `motion`: a motion on the user's own rig (it is retargeted, and results can
 * be read back on that rig) or a canonical motion from meo_motion_retarget. `opts` may be NULL; a
 * version 1 or 2 struct is still accepted (the later fields then take their defaults). With
 * infiller "diffusion", a missing, truncated or damaged model file is MEO_ERROR_IO, a model of
 * another format version MEO_ERROR_UNSUPPORTED, one of another shape MEO_ERROR_INVALID_ARGUMENT,
 * each naming the file; in a libmeo built without libtorch "diffusion" is MEO_ERROR_UNSUPPORTED. */
MEO_API meo_status meo_session_create(meo_session** out, const meo_motion* motion, const meo_session_options* opts);

/* Releases a session and every motion on its stack. Accepts NULL. */
MEO_API void meo_session_free(meo_session* session);

/* Number of motions on the stack (motion_0 included); 0 for NULL. */
MEO_API int32_t meo_session_motion_count(const meo_session* session);

/* The frame get_current_frame() returns (the host's playhead); clamped to the loaded motion. */
MEO_API meo_status meo_session_set_playhead(meo_session* session, int32_t frame);

/* Runs a program (Python text or JSON). `instruction` (may be NULL) is recorded in the history.
 * On success *out_index (may be NULL) receives the new motion's index. Errors name the line and
 * the problem, in words meant to be shown to a user or fed back to an LLM. */
MEO_API meo_status meo_session_run(int32_t* out_index, meo_session* session, const char* program,
                                   const char* instruction);

#define MEO_EDIT_OPTIONS_VERSION 4

typedef struct meo_edit_options {
  unsigned int version; /* MEO_EDIT_OPTIONS_VERSION */
  /* "rules" (the offline rule translator) or "llm" (an OpenAI-compatible endpoint); NULL (the INIT
   * value since version 3): the session's default translator (meo_session_options.translator),
   * else the rules. */
  const char* translator;
  /* LLM settings, as in meo_translator_options: NULL / 0 take MEO_LLM_BASE_URL, MEO_LLM_MODEL,
   * MEO_LLM_API_KEY (or OPENAI_API_KEY) from the environment, and the defaults below. The key is
   * never logged. */
  const char* llm_base_url;
  const char* llm_model;
  const char* llm_api_key;
  /* Version 3: sent as given, 0 included; negative (the INIT value): MEO_LLM_TEMPERATURE, else 0.2.
   * A version 1 or 2 struct takes 0 (or less) as that default. */
  double llm_temperature;
  double llm_timeout_seconds;  /* per request; 0: MEO_LLM_TIMEOUT, else 60 */
  double llm_deadline_seconds; /* all retries of one request; 0: MEO_LLM_DEADLINE, else 180 */
  meo_cancel_fn cancel;        /* may be NULL; checked while an LLM request runs */
  void* cancel_user_data;
  /* Version 2. A translator handle (meo_translator_create); when set it replaces `translator`
   * and the llm_* fields above. NULL: those fields, or the session's default translator. */
  const meo_translator* translator_handle;
  /* Version 3, as in meo_translator_options version 2: replies per instruction (0: MEO_LLM_TRIES,
   * else 3), max_tokens (0: MEO_LLM_MAX_TOKENS, else not sent), seed (negative: MEO_LLM_SEED, else
   * not sent), structured output ("schema", "grammar", "none"; NULL: MEO_LLM_STRUCTURED, else
   * "schema"). */
  int llm_max_tries;
  int llm_max_tokens;
  int64_t llm_seed;
  const char* llm_structured;
  /* Version 4. The motion the edit starts from, by index; -1 (the INIT value): the latest. An earlier
   * motion branches: the translator reads that motion and its history, the result is the next
   * motion, and the motions after it are kept. MEO_ERROR_OUT_OF_RANGE for a motion that does not
   * exist or was dropped for the memory budget. */
  int32_t from;
} meo_edit_options;

#define MEO_EDIT_OPTIONS_INIT \
  { MEO_EDIT_OPTIONS_VERSION, NULL, NULL, NULL, NULL, -1.0, 0.0, 0.0, NULL, NULL, NULL, 0, 0, -1, NULL, -1 }

MEO_API meo_status meo_edit_options_init(meo_edit_options* opts, unsigned int version);

/* Edits from plain language: "kick higher", "faster", "after you kick, guard your face with your
 * hands", "no, the other leg", "undo" (docs/NATURAL_LANGUAGE.md). `context` (may be NULL) describes
 * the motion ("a person kicks with the right leg"). `opts` may be NULL: the offline rule translator.
 * With the LLM translator a program that does not validate goes back to the model with the error (3
 * tries in all), and a failed fidelity check once. On success *out_index (may be NULL) receives the
 * new motion; its report's "translation" lists the tries. An instruction that is not understood gives
 * MEO_ERROR_INVALID_ARGUMENT with one sentence naming what was not understood; a question from the
 * model back to the user MEO_QUESTION, meo_last_error_message() holding the question; endpoint failures
 * MEO_ERROR_IO; MEO_ERROR_UNSUPPORTED for "llm" in a libmeo built without the LLM module;
 * MEO_ERROR_CANCELLED when the cancel callback asked to stop. The session is unchanged on any
 * error. The edit report names the infill that ran ("infiller"; "auto" is the spline); no infill
 * stands in for another: one that cannot run is an error. */
MEO_API meo_status meo_session_edit_text(int32_t* out_index, meo_session* session, const char* instruction,
                                         const char* context, const meo_edit_options* opts);

/* A new handle on motion `index` (free with meo_motion_free): on the source rig when
 * `on_source_rig` is non-zero and the session has one, else on the canonical body. */
MEO_API meo_status meo_session_motion(meo_motion** out, const meo_session* session, int32_t index, int on_source_rig);

/* The edit report of motion `index` (>= 1) as JSON ("meo-edit-report", version 1): resolved frames
 * and fidelity check per MEO, windows, preserved frames, G-MPJPE, timings. Free with meo_string_free. */
MEO_API meo_status meo_session_report_json(char** out, const meo_session* session, int32_t index);

/* The program that made motion `index` (>= 1), as canonical Python. Free with meo_string_free. */
MEO_API meo_status meo_session_program(char** out, const meo_session* session, int32_t index);

/* The frame of motion `index` where `joint` reaches `moment` (highest, lowest, midrange_height,
 * furthest_from_body, closest_to_body, touches_ground, leaves_ground); with `is_verb`, the next
 * significant extremum after it, as a program's time functions resolve it. */
MEO_API meo_status meo_session_query(int32_t* out_frame, const meo_session* session, int32_t index, const char* joint,
                                     const char* moment, int is_verb);

/* Ground-contact runs of `foot` ("left_foot" or "right_foot") in motion `index`, as pairs of
 * inclusive frames: out_pairs[2k], out_pairs[2k+1]. `capacity` is the number of int32 `out_pairs`
 * holds; *out_count receives the number of runs (even when they do not all fit: then
 * MEO_ERROR_OUT_OF_RANGE). */
MEO_API meo_status meo_session_contacts(int32_t* out_pairs, size_t capacity, int32_t* out_count,
                                        const meo_session* session, int32_t index, const char* foot);

/* The time in motion 0 (seconds) that each frame of motion `index` shows: a retimed edit ("faster",
 * a pause) maps its frames back to the source's clock, through every edit it was made from (an
 * edit without retiming keeps the source's times; motion 0 gives frame / fps). Use it to keep
 * sound, events or a second character in step with an edit. `capacity` is the number of doubles
 * `out_times` holds; *out_count receives the motion's frame count (even when it does not fit: then
 * MEO_ERROR_OUT_OF_RANGE and nothing is written). */
MEO_API meo_status meo_session_source_times(double* out_times, size_t capacity, int32_t* out_count,
                                            const meo_session* session, int32_t index);

/* Parses and validates a program without running it; *out receives it as canonical Python
 * (as_json = 0) or JSON (as_json != 0). Free with meo_string_free. */
MEO_API meo_status meo_program_normalize(char** out, const char* program, int as_json);

#ifdef __cplusplus
}
#endif

#endif /* MEO_SESSION_H */
