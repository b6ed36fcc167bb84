#include "vk/keep_libraries.h"

#ifdef LOOKOUT_SANITIZE
#include <dlfcn.h>
#include <link.h>
#endif

namespace lookout::gpu {

void keepLoadedLibraries() {
#ifdef LOOKOUT_SANITIZE
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void*) {
        // RTLD_NOLOAD: only what is loaded already; NODELETE stays with the object.
        if (info->dlpi_name && info->dlpi_name[0] == '/')
          dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
#endif
}

}  // namespace lookout::gpu
