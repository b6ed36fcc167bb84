// The device a command runs on: --device / LOOKOUT_DEVICE, --validate / LOOKOUT_VALIDATION.
#pragma once

#include "vk/context.h"

#include <CLI/CLI.hpp>

#include <string>

namespace lookout::app {

struct DeviceArgs {
  std::string device;
  bool validate = false;
};
void addDeviceOptions(CLI::App& cmd, DeviceArgs& args);
gpu::ContextOptions contextOptions(const DeviceArgs& args);
// 3 when validation was on and reported anything (after printing how many), else `exitCode`.
int validationExitCode(const gpu::Context& ctx, int exitCode);

}  // namespace lookout::app
