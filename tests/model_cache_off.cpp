// Linked into every test executable: the compiled-model file cache
// (rmpcatch/sim/model_file_cache.hpp) starts off in tests, so that no test
// writes into the user's own cache (~/.cache/rmpcatch) and the tests that
// count MJCF compilations count them whatever an earlier run left there. The
// cache's own tests point it at a temporary folder (and the rmpcatch processes
// a test starts inherit the setting).
#include <cstdlib>

namespace {
const int kModelCacheOff = setenv("RMPCATCH_MODEL_CACHE", "off", 1);
}  // namespace
