#include "io/library_versions.h"

#include <assimp/version.h>
#include <libdeflate.h>
#include <lzf.h>
#include <png.h>
#include <vulkan/vulkan.h>
#include <zlib.h>

namespace lookout::io {

std::string libraryVersions() {
  const auto v = [](unsigned a, unsigned b, unsigned c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
  };
  return "Vulkan headers " +
         v(VK_API_VERSION_MAJOR(VK_HEADER_VERSION_COMPLETE),
           VK_API_VERSION_MINOR(VK_HEADER_VERSION_COMPLETE), VK_HEADER_VERSION) +
         ", Assimp " + v(aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch()) +
         ", libpng " + png_get_libpng_ver(nullptr) + ", zlib " + zlibVersion() + ", libdeflate " +
         LIBDEFLATE_VERSION_STRING + ", LZF " + std::to_string(LZF_VERSION >> 8) + "." +
         std::to_string(LZF_VERSION & 0xFF);
}

}  // namespace lookout::io
