// `lookout devices`: what Vulkan sees, and which device lookout would use.
#include "app/cli/commands.h"
#include "vk/context.h"

#include <cstdio>

namespace lookout::app {

void addDevicesCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand(
      "devices",
      "List the Vulkan devices; '*' marks the one lookout would use.\n"
      "Choose with --device NAME (a case-insensitive part of the name) or LOOKOUT_DEVICE.\n"
      "CPU devices such as lavapipe (llvmpipe) are accepted.");
  static std::string device;
  cmd->add_option("--device", device, "Part of a device name, as for the other commands");
  cmd->callback([&exitCode] {
    const std::vector<gpu::DeviceInfo> devices = gpu::listDevices();
    std::string wanted = device.empty() ? gpu::contextOptionsFromEnvironment().device : device;
    size_t chosen = devices.size();
    std::string why;
    try {
      chosen = gpu::chooseDevice(devices, wanted);
    } catch (const std::exception& e) {
      why = e.what();
    }
    for (size_t i = 0; i < devices.size(); ++i) {
      const auto& d = devices[i];
      std::printf("%s %zu: %s (%s, Vulkan %u.%u.%u, %s)%s%s\n", i == chosen ? "*" : " ", i,
                  d.name.c_str(), gpu::deviceTypeName(d.type), VK_API_VERSION_MAJOR(d.apiVersion),
                  VK_API_VERSION_MINOR(d.apiVersion), VK_API_VERSION_PATCH(d.apiVersion),
                  d.driver.c_str(), d.suitable ? "" : " -- unusable: ", d.whyNot.c_str());
    }
    if (chosen == devices.size()) {
      std::fprintf(stderr, "lookout: %s\n", why.c_str());
      exitCode = 2;
    }
  });
}

}  // namespace lookout::app
