// Tells the diffusion layer where libmeo.so lives, so that a model lookup without a folder finds
// the model shipped with this installation (<libdir>/../share/meo/models) even after the install
// was moved (README.md, "Install"; include/meo/diffusion/diffusion_infiller.hpp, default_model_dir).
#include "self_location.hpp"

#ifdef MEO_HAVE_TORCH
#include "meo/diffusion/diffusion_infiller.hpp"

namespace {

// Runs when libmeo.so is loaded: one dladdr and realpath.
const bool kLibraryDirSet = [] {
  meo::diffusion::set_library_dir(meo::capi::library_dir());
  return true;
}();

}  // namespace
#endif
