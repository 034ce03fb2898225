/*
 * meo: common definitions of the C ABI (versions, status codes, errors, logging).
 *
 * Conventions (all meo_*.h headers):
 *  - Functions are meo_<module>_<verb>. Handles are opaque pointers.
 *  - Out-parameters come first. An object returned through `**out` belongs to the caller and is
 *    released with that type's _free function, which accepts NULL.
 *  - Fallible functions return a meo_status; on failure meo_last_error_message() describes the
 *    problem (file, line, what was expected). No C++ exception crosses this boundary.
 *  - Option structs start with a `version` field; initialise them with the *_INIT macro or the
 *    *_init() function (for FFI callers) before setting fields.
 *  - Thread safety is stated on each handle type.
 */
#ifndef MEO_COMMON_H
#define MEO_COMMON_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#if defined(MEO_BUILDING_LIBRARY)
#define MEO_API __declspec(dllexport)
#else
#define MEO_API __declspec(dllimport)
#endif
#else
#define MEO_API __attribute__((visibility("default")))
#endif

#define MEO_VERSION_MAJOR 0
#define MEO_VERSION_MINOR 1
#define MEO_VERSION_PATCH 0
/* Single number for compile-time checks: major * 10000 + minor * 100 + patch. */
#define MEO_VERSION_NUMBER (MEO_VERSION_MAJOR * 10000 + MEO_VERSION_MINOR * 100 + MEO_VERSION_PATCH)
#define MEO_VERSION_STRING "0.1.0"

/* Status codes. The values are pinned and never change. */
typedef enum meo_status {
  MEO_OK = 0,
  MEO_ERROR_INVALID_ARGUMENT = -1, /* NULL where a value is required, out-of-domain value */
  MEO_ERROR_IO = -2,               /* a file cannot be opened, read or written */
  MEO_ERROR_PARSE = -3,            /* malformed file content */
  MEO_ERROR_UNSUPPORTED = -4,      /* valid but not supported (e.g. an unknown format version) */
  MEO_ERROR_OUT_OF_RANGE = -5,     /* frame or joint index outside the motion, buffer too small */
  MEO_ERROR_RIG = -6,              /* the skeleton cannot be mapped to the canonical body */
  MEO_ERROR_CANCELLED = -7,        /* the caller's cancel callback asked to stop */
  MEO_QUESTION = -8,               /* the translator asks the user a question (the message); nothing changed */
  MEO_ERROR_INTERNAL = -100        /* a bug in meo; please report it */
} meo_status;

/* Run-time version, e.g. "0.1.0". Compare with MEO_VERSION_STRING to check that the loaded
 * library is the one a binding was written for. Never NULL. */
MEO_API const char* meo_version(void);

/* Run-time version as MEO_VERSION_NUMBER. */
MEO_API int meo_version_number(void);

/* Message describing the last failure on the calling thread ("" if none). The pointer stays
 * valid until the next meo call on this thread. Never NULL. */
MEO_API const char* meo_last_error_message(void);

/* Short name of a status code ("MEO_ERROR_PARSE"). Never NULL. */
MEO_API const char* meo_status_name(meo_status status);

/* Releases a string (or buffer) returned by meo. Accepts NULL. */
MEO_API void meo_string_free(char* s);

/* Log levels passed to a log callback. */
#define MEO_LOG_DEBUG 0
#define MEO_LOG_INFO 1
#define MEO_LOG_WARNING 2
#define MEO_LOG_ERROR 3

/* Receives progress of long work (LLM requests, retries) and warnings. `message` is valid during the
 * call only. It may be called from the thread that called into meo; keep it short. */
typedef void (*meo_log_fn)(int level, const char* message, void* user_data);

/* Installs a process-wide log callback (NULL: no logging, the default). Thread-safe. */
MEO_API void meo_set_log_callback(meo_log_fn callback, void* user_data);

#ifdef __cplusplus
}
#endif

#endif /* MEO_COMMON_H */
