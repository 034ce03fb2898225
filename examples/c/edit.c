/* Edit a BVH with an MEO program through the C ABI: load, start a session, run the program, print
 * the report, write the result on the file's own rig.
 * Usage: example_c_edit IN.bvh OUT.bvh [PROGRAM_TEXT] */
#include <stdio.h>

#include "meo/meo.h"

static const char* kDefault =
    "def edit():\n"
    "    # raise the left foot higher at the top of its highest kick\n"
    "    load_motion(\"motion_0\")\n"
    "    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"))\n"
    "    save_motion(\"motion_1\")\n";

int main(int argc, char** argv) {
  meo_motion* clip = NULL;
  meo_session* session = NULL;
  meo_motion* edited = NULL;
  char* report = NULL;
  int32_t index = 0;
  int rc = 1;
  if (argc < 3) {
    fprintf(stderr, "usage: %s IN.bvh OUT.bvh [PROGRAM_TEXT]\n", argv[0]);
    return 2;
  }
  if (meo_motion_load(&clip, argv[1], NULL) != MEO_OK) goto done;
  if (meo_session_create(&session, clip, NULL) != MEO_OK) goto done;
  if (meo_session_run(&index, session, argc > 3 ? argv[3] : kDefault, "example edit") != MEO_OK) goto done;
  if (meo_session_report_json(&report, session, index) != MEO_OK) goto done;
  printf("%s\n", report);
  if (meo_session_motion(&edited, session, index, 1) != MEO_OK) goto done;
  if (meo_motion_save(edited, argv[2]) != MEO_OK) goto done;
  printf("wrote %s: motion_%d, %d frames\n", argv[2], (int)index, (int)meo_motion_frame_count(edited));
  rc = 0;
done:
  if (rc != 0) fprintf(stderr, "error: %s\n", meo_last_error_message());
  meo_string_free(report);
  meo_motion_free(edited);
  meo_session_free(session);
  meo_motion_free(clip);
  return rc;
}
