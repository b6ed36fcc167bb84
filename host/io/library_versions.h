// `lookout --version`: the libraries this build was made with, one line.
#pragma once

#include <string>

namespace lookout::io {

// "Vulkan headers 1.3.239, Assimp 5.2.5, libpng 1.6.39, zlib 1.2.13, libdeflate 1.14, LZF 1.5"
std::string libraryVersions();

}  // namespace lookout::io
