// Runs before main in every GPU test binary: the Vulkan loader sees only the expected ICD
// (lavapipe unless configured otherwise), lookout picks the expected device, and validation is
// on, also for the lookout processes the CLI tests start (they inherit the environment).
#include <cstdlib>

namespace {

struct GpuTestEnvironment {
  GpuTestEnvironment() {
    setenv("VK_DRIVER_FILES", LOOKOUT_TEST_ICD, 1);
    setenv("VK_ICD_FILENAMES", LOOKOUT_TEST_ICD, 1);  // loaders before 1.3.234
    setenv("LOOKOUT_DEVICE", LOOKOUT_TEST_DEVICE, 1);
    setenv("LOOKOUT_VALIDATION", "1", 1);
    // Tests keep their pipeline cache in the build tree, not in the user's home.
    setenv("XDG_CACHE_HOME", LOOKOUT_TEST_OUT "/cache", 1);
  }
};

const GpuTestEnvironment environment;

}  // namespace
