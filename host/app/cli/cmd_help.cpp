// `lookout help [COMMAND]` and `lookout --version`.
#include "app/cli/commands.h"
#include "app/cli/usage_error.h"
#include "io/library_versions.h"
#include "vk/context.h"

#include <cstdio>

namespace lookout::app {

void addHelpCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("help",
                                 "Show what lookout or one of its commands does. Example:\n"
                                 "  lookout help render");
  static std::string name;
  cmd->add_option("COMMAND", name, "The command to explain (render, cull, explain, ...)");
  cmd->callback([&app] {
    if (name.empty()) {
      // app.help() would show the selected command's (this one's) help.
      std::fputs(
          app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal).c_str(),
          stdout);
      return;
    }
    for (CLI::App* sub : app.get_subcommands({}))
      if (sub->check_name(name) && name != "help") {
        std::fputs(sub->help().c_str(), stdout);
        return;
      }
    std::string names;
    for (CLI::App* sub : app.get_subcommands({}))
      names += (names.empty() ? "" : ", ") + sub->get_name();
    throw UsageError("help: no command '" + name + "'; the commands are " + names);
  });
}

void addVersionFlag(CLI::App& app) {
  app.add_flag_callback(
      "--version",
      [] {
        std::printf("lookout %s\n", LOOKOUT_VERSION);
        try {
          const std::vector<gpu::DeviceInfo> devices = gpu::listDevices();
          const size_t i = gpu::chooseDevice(devices, gpu::contextOptionsFromEnvironment().device);
          const gpu::DeviceInfo& d = devices[i];
          std::printf("device    %s (%s, Vulkan %u.%u.%u, %s)\n", d.name.c_str(),
                      gpu::deviceTypeName(d.type), VK_API_VERSION_MAJOR(d.apiVersion),
                      VK_API_VERSION_MINOR(d.apiVersion), VK_API_VERSION_PATCH(d.apiVersion),
                      d.driver.c_str());
        } catch (const std::exception& e) {
          std::printf("device    none usable: %s\n", e.what());
        }
        std::printf("libraries %s\n", io::libraryVersions().c_str());
        throw CLI::Success();
      },
      "Print lookout's version, the Vulkan device it would use and the libraries it was built "
      "with");
}

}  // namespace lookout::app
