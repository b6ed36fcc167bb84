// For the sanitizer build (LOOKOUT_SANITIZE): the Vulkan loader unloads the driver and the layers
// at vkDestroyInstance, after which LeakSanitizer can neither follow their pointers nor name
// them in a stack, so a leak inside lavapipe, LLVM or the validation layer would be reported
// against "<unknown module>" and could not be suppressed by library name. Pinning every library
// loaded so far (RTLD_NODELETE) keeps them to the end of the process. A no-op in other builds.
#pragma once

namespace lookout::gpu {

void keepLoadedLibraries();

}  // namespace lookout::gpu
