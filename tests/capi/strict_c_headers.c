/* Compiled as strict C99 (-std=c99 -Wall -Wextra -pedantic -Werror): the public headers must be
 * plain C. Each header is included on its own first, then the umbrella. */
#include "meo/meo.h"
#include "meo/meo_common.h"
#include "meo/meo_inbetween.h"
#include "meo/meo_limits.h"
#include "meo/meo_motion.h"

int main(void) {
  meo_motion_load_options load = MEO_MOTION_LOAD_OPTIONS_INIT;
  meo_retarget_options rt = MEO_RETARGET_OPTIONS_INIT;
  meo_inbetween_options ib = MEO_INBETWEEN_OPTIONS_INIT;
  (void)ib;
  (void)load;
  (void)rt;
  return MEO_VERSION_NUMBER > 0 ? 0 : 1;
}
