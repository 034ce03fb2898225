/*
 * meo: model and translator handles (docs/ARCHITECTURE.md, "Handles").
 *
 * A meo_model is a diffusion infill model pair (root + body), loaded once and shared read-only by
 * any number of sessions on any threads. Sessions take a reference: the caller may free its handle
 * while sessions still use the model (the model is released with its last user).
 * The diffusion code lives in a module loaded on first use (libmeo_diffusion.so beside libmeo.so);
 * libmeo itself does not link libtorch.
 *
 * A meo_translator is a plain-language translator configuration ("rules", or "llm" with its
 * endpoint settings). It is immutable once created and may be shared by sessions and threads.
 * The LLM client lives in a module loaded on first use (libmeo_llm.so beside libmeo.so).
 *
 * Thread safety: both handle types are immutable after creation; any number of threads may use
 * one at once. Freeing a handle while another thread is inside a call that takes it is an error.
 */
#ifndef MEO_MODEL_H
#define MEO_MODEL_H

#include "meo_common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct meo_model meo_model;

/* Loads the model pair from folder `dir` (root.pt, root.json, body.pt, body.json). `dir` NULL:
 * $MEO_MODEL_DIR, else share/meo/models of the installation libmeo.so itself was loaded from
 * (found from the library's own location, so a moved install still works), else the source
 * tree's models/. Errors, each naming the file: a missing, truncated or damaged file
 * MEO_ERROR_IO; another format version MEO_ERROR_UNSUPPORTED; a sidecar field out of range or a
 * model of another shape MEO_ERROR_INVALID_ARGUMENT; an unreadable sidecar MEO_ERROR_PARSE;
 * the diffusion module missing or a libmeo built without it MEO_ERROR_UNSUPPORTED. A failed load
 * leaves nothing cached: a later load of a good folder works. */
MEO_API meo_status meo_model_load(meo_model** out, const char* dir);

/* The same from memory: the two TorchScript/torch-serialized weight files and their JSON
 * sidecars (the sidecar texts are NUL-terminated; the weights are `*_size` bytes, copied). */
MEO_API meo_status meo_model_load_memory(meo_model** out, const void* root_weights, size_t root_size,
                                         const char* root_json, const void* body_weights, size_t body_size,
                                         const char* body_json);

/* Releases the caller's reference. Accepts NULL. */
MEO_API void meo_model_free(meo_model* model);

/* A JSON description of the model (folder, fps, frames, training steps, feature width). Free
 * with meo_string_free. */
MEO_API meo_status meo_model_info_json(char** out, const meo_model* model);

typedef struct meo_translator meo_translator;

/* Returns non-zero to cancel a running LLM request (the call then returns MEO_ERROR_CANCELLED). */
typedef int (*meo_cancel_fn)(void* user_data);

#define MEO_TRANSLATOR_OPTIONS_VERSION 2

typedef struct meo_translator_options {
  unsigned int version; /* MEO_TRANSLATOR_OPTIONS_VERSION */
  /* "rules" (the offline rule translator, the default) or "llm" (an OpenAI-compatible endpoint). */
  const char* kind;
  /* LLM settings; NULL / 0 take MEO_LLM_BASE_URL, MEO_LLM_MODEL, MEO_LLM_API_KEY (or
   * OPENAI_API_KEY) from the environment at creation time, and the defaults below. The key is
   * never logged. Only http:// and https:// URLs are accepted. */
  const char* llm_base_url;
  const char* llm_model;
  const char* llm_api_key;
  /* Sampling temperature. Version 2: sent as given, 0 included; negative (the INIT value):
   * MEO_LLM_TEMPERATURE, else 0.2. A version 1 struct takes 0 (or less) as that default. */
  double llm_temperature;
  double llm_timeout_seconds;  /* per request; 0: MEO_LLM_TIMEOUT, else 60 */
  double llm_deadline_seconds; /* all retries of one request; 0: MEO_LLM_DEADLINE, else 180 */
  /* Version 2. Model replies per instruction (the closed loop); 0: MEO_LLM_TRIES, else 3. */
  int llm_max_tries;
  /* Version 2. max_tokens of each request; 0: MEO_LLM_MAX_TOKENS, else not sent. */
  int llm_max_tokens;
  /* Version 2. The request's seed (>= 0); negative: MEO_LLM_SEED, else not sent. */
  int64_t llm_seed;
  /* Version 2. Structured output: "schema" (response_format json_schema), "grammar" (a GBNF
   * `grammar` field, as llama.cpp's server takes) or "none"; NULL: MEO_LLM_STRUCTURED, else "schema". */
  const char* llm_structured;
} meo_translator_options;

#define MEO_TRANSLATOR_OPTIONS_INIT \
  { MEO_TRANSLATOR_OPTIONS_VERSION, "rules", NULL, NULL, NULL, -1.0, 0.0, 0.0, 0, 0, -1, NULL }

MEO_API meo_status meo_translator_options_init(meo_translator_options* opts, unsigned int version);

/* Creates a translator configuration (copies every string). "llm" loads the LLM module; a missing
 * module or a libmeo built without it is MEO_ERROR_UNSUPPORTED. Free with meo_translator_free. */
MEO_API meo_status meo_translator_create(meo_translator** out, const meo_translator_options* opts);

MEO_API void meo_translator_free(meo_translator* translator);

#ifdef __cplusplus
}
#endif

#endif /* MEO_MODEL_H */
