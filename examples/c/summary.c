/* Loads a BVH file through the C ABI and prints a summary: frames, rate, joints, the rig it was
 * recognised as, and where the head is at the first frame of the canonical body. */
#include <meo/meo.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  meo_motion* motion = NULL;
  meo_motion* body = NULL;
  meo_motion_load_options load = MEO_MOTION_LOAD_OPTIONS_INIT;
  double* positions = NULL;
  int32_t joints, j;
  int rc = 1;
  if (argc < 2) {
    fprintf(stderr, "usage: %s FILE.bvh [FPS_OVERRIDE]\n", argv[0]);
    return 2;
  }
  if (argc > 2) load.fps_override = atof(argv[2]);
  if (meo_motion_load(&motion, argv[1], &load) != MEO_OK) {
    fprintf(stderr, "error: %s\n", meo_last_error_message());
    return 1;
  }
  printf("meo %s\n", meo_version());
  printf("%s: %d frames at %g fps, %d joints\n", argv[1], meo_motion_frame_count(motion), meo_motion_fps(motion),
         meo_motion_joint_count(motion));
  if (meo_motion_retarget(&body, motion, NULL) != MEO_OK) {
    fprintf(stderr, "error: %s\n", meo_last_error_message());
    goto done;
  }
  joints = meo_motion_joint_count(body);
  positions = (double*)malloc(sizeof(double) * 3 * (size_t)joints);
  if (positions == NULL || meo_motion_joint_positions(positions, 3 * (size_t)joints, body, 0, 1) != MEO_OK) {
    fprintf(stderr, "error: %s\n", meo_last_error_message());
    goto done;
  }
  printf("rig: %s; canonical body at frame 0:\n", meo_motion_rig_name(body));
  for (j = 0; j < joints; ++j) {
    printf("  %-15s %7.3f %7.3f %7.3f\n", meo_motion_joint_name(body, j), positions[3 * j], positions[3 * j + 1],
           positions[3 * j + 2]);
  }
  rc = 0;
done:
  free(positions);
  meo_motion_free(body);
  meo_motion_free(motion);
  return rc;
}
