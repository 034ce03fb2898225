/* A C host with a log callback gets the lines the learned-infill module logs: the module links the
 * one core of the process, so it writes to the same log sink as libmeo (docs/ARCHITECTURE.md,
 * "Modules"). With a private copy of the core in the module, this host saw none of them.
 * Usage: module_log_capi_test CLIP.bvh. Exit 77 (skip) when the module is not built. */
#include <stdio.h>
#include <string.h>

#include "meo/meo.h"

static int g_lines = 0;
static int g_model_lines = 0;

static void collect(int level, const char* message, void* user_data) {
  (void)user_data;
  ++g_lines;
  printf("log %d: %s\n", level, message);
  if (strncmp(message, "diffusion model: ", 17) == 0) ++g_model_lines;
}

int main(int argc, char** argv) {
  meo_motion* clip = NULL;
  meo_session* session = NULL;
  meo_session_options options;
  int32_t index = -1;
  meo_status st;
  const char* program =
      "def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"head\", \"flex\", at_frame(30))\n"
      "    save_motion(\"motion_1\")\n";
  if (argc != 2) {
    fprintf(stderr, "usage: module_log_capi_test CLIP.bvh\n");
    return 2;
  }
  meo_set_log_callback(collect, NULL);
  if (meo_motion_load(&clip, argv[1], NULL) != MEO_OK) {
    fprintf(stderr, "cannot load %s: %s\n", argv[1], meo_last_error_message());
    return 1;
  }
  meo_session_options_init(&options, MEO_SESSION_OPTIONS_VERSION);
  options.infiller = "diffusion"; /* the shipped model, found beside libmeo or in the source tree */
  st = meo_session_create(&session, clip, &options);
  if (st == MEO_ERROR_UNSUPPORTED) {
    printf("skipped: %s\n", meo_last_error_message());
    meo_motion_free(clip);
    return 77;
  }
  if (st != MEO_OK) {
    fprintf(stderr, "meo_session_create: %s\n", meo_last_error_message());
    return 1;
  }
  if (meo_session_run(&index, session, program, NULL) != MEO_OK || index != 1) {
    fprintf(stderr, "meo_session_run: %s\n", meo_last_error_message());
    return 1;
  }
  meo_session_free(session);
  meo_motion_free(clip);
  meo_set_log_callback(NULL, NULL);
  printf("%d log lines, %d naming the diffusion model\n", g_lines, g_model_lines);
  if (g_model_lines != 1) {
    fprintf(stderr, "expected the module's one 'diffusion model: DIR' line through the host's callback\n");
    return 1;
  }
  return 0;
}
