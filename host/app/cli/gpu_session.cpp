#include "app/cli/gpu_session.h"

#include <cstdio>

namespace lookout::app {

void addDeviceOptions(CLI::App& cmd, DeviceArgs& a) {
  cmd.add_option("--device", a.device, "Part of the Vulkan device name (or LOOKOUT_DEVICE)");
  cmd.add_flag("--validate", a.validate,
               "Run with the Khronos validation layer (core + synchronization); exit 3 on any "
               "message. Also LOOKOUT_VALIDATION=1");
}

gpu::ContextOptions contextOptions(const DeviceArgs& a) {
  gpu::ContextOptions o = gpu::contextOptionsFromEnvironment();
  if (!a.device.empty()) o.device = a.device;
  o.validation = o.validation || a.validate;
  return o;
}

int validationExitCode(const gpu::Context& ctx, int exitCode) {
  if (ctx.validationEnabled() && ctx.validationMessages() > 0) {
    std::fprintf(stderr, "lookout: %u Vulkan validation messages (see above)\n",
                 ctx.validationMessages());
    return 3;
  }
  return exitCode;
}

}  // namespace lookout::app
