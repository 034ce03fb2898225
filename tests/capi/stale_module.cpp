// A module with the right file name and entry points but another ABI string: libmeo must refuse it
// with a message naming both strings (model_capi_test, MissingModule with a stale module).
struct Table {
  const char* abi;
};
static const Table kTable = {"meo-diffusion-module/0 an older build"};
extern "C" __attribute__((visibility("default"))) const Table* meo_diffusion_module_v1(void) { return &kTable; }
extern "C" __attribute__((visibility("default"))) const Table* meo_llm_module_v1(void) { return &kTable; }
