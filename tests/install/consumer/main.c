#include <meo/meo.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char** argv) {
  meo_motion* m = NULL;
  if (strcmp(meo_version(), MEO_VERSION_STRING) != 0) return 3;
  if (argc < 2 || meo_motion_load(&m, argv[1], NULL) != MEO_OK) {
    fprintf(stderr, "consumer: %s\n", meo_last_error_message());
    return 1;
  }
  printf("consumer: %d frames\n", meo_motion_frame_count(m));
  meo_motion_free(m);
  return 0;
}
