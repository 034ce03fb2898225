/* An outside host of an installed (and moved) libmeo: loads a clip, edits it with the default
 * session options (no model folder, no environment; the infiller given, else "auto", the spline),
 * prints the edit report on stdout and every log message on stderr as "meo log LEVEL: MESSAGE".
 * tests/install/relocate_test.sh runs it with "diffusion" and checks that the report's infiller is
 * "diffusion" and that the model came from the moved prefix.
 * Usage: edit_consumer IN.bvh [INFILLER] */
#include <meo/meo.h>
#include <stdio.h>
#include <string.h>

static void print_log(int level, const char* message, void* user_data) {
  (void)user_data;
  fprintf(stderr, "meo log %d: %s\n", level, message);
}

static const char* kProgram =
    "def edit():\n"
    "    load_motion(\"motion_0\")\n"
    "    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"))\n"
    "    save_motion(\"motion_1\")\n";

int main(int argc, char** argv) {
  meo_motion* clip = NULL;
  meo_session* session = NULL;
  meo_session_options opts;
  char* report = NULL;
  int32_t index = 0;
  int rc = 1;
  if (argc < 2) {
    fprintf(stderr, "usage: %s IN.bvh [INFILLER]\n", argv[0]);
    return 2;
  }
  if (strcmp(meo_version(), MEO_VERSION_STRING) != 0) {
    fprintf(stderr, "edit_consumer: header %s, library %s\n", MEO_VERSION_STRING, meo_version());
    return 3;
  }
  meo_set_log_callback(print_log, NULL);
  if (meo_session_options_init(&opts, MEO_SESSION_OPTIONS_VERSION) != MEO_OK) goto done;
  if (argc > 2) opts.infiller = argv[2];
  if (meo_motion_load(&clip, argv[1], NULL) != MEO_OK) goto done;
  if (meo_session_create(&session, clip, &opts) != MEO_OK) goto done;
  if (meo_session_run(&index, session, kProgram, "raise the left foot at its highest") != MEO_OK) goto done;
  if (meo_session_report_json(&report, session, index) != MEO_OK) goto done;
  printf("%s\n", report);
  rc = 0;
done:
  if (rc != 0) fprintf(stderr, "edit_consumer: %s\n", meo_last_error_message());
  meo_string_free(report);
  meo_session_free(session);
  meo_motion_free(clip);
  return rc;
}
