/*
 * meo: iterative motion editing with natural language. Umbrella header of the C ABI.
 * See meo_common.h for the conventions every function follows.
 */
#ifndef MEO_H
#define MEO_H

#include "meo_common.h"
#include "meo_inbetween.h"
#include "meo_limits.h"
#include "meo_model.h"
#include "meo_motion.h"
#include "meo_session.h"

#endif /* MEO_H */
