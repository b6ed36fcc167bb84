#include "vk/pipeline_cache.h"

#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace lookout::gpu {

namespace {

constexpr size_t kHeaderSize = 16 + VK_UUID_SIZE;      // VkPipelineCacheHeaderVersionOne
constexpr std::uintmax_t kMaxCacheBytes = 256u << 20;  // beyond this, not ours

uint32_t readU32(const std::vector<std::byte>& d, size_t at) {
  uint32_t v;
  std::memcpy(&v, d.data() + at, 4);
  return v;
}

}  // namespace

std::string pipelineCachePath(const VkPhysicalDeviceProperties& device) {
  const char* off = std::getenv("LOOKOUT_PIPELINE_CACHE");
  if (off && std::strcmp(off, "0") == 0) return "";
  namespace fs = std::filesystem;
  fs::path dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/')
    dir = fs::path(xdg) / "lookout";
  else if (const char* home = std::getenv("HOME"); home && *home == '/')
    dir = fs::path(home) / ".cache" / "lookout";
  else
    return "";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) return "";
  // Owner-only: the file decides what code the driver trusts, so nobody else may write it.
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace, ec);
  char name[96];
  std::snprintf(name, sizeof(name), "pipelines-%04x-%04x-", device.vendorID, device.deviceID);
  std::string file = name;
  for (uint8_t b : device.pipelineCacheUUID) {
    std::snprintf(name, sizeof(name), "%02x", b);
    file += name;
  }
  return (dir / (file + ".bin")).string();
}

bool pipelineCacheMatches(const std::vector<std::byte>& d, const VkPhysicalDeviceProperties& p) {
  if (d.size() < kHeaderSize) return false;
  return readU32(d, 0) >= kHeaderSize && readU32(d, 0) <= d.size() &&
         readU32(d, 4) == VK_PIPELINE_CACHE_HEADER_VERSION_ONE && readU32(d, 8) == p.vendorID &&
         readU32(d, 12) == p.deviceID &&
         std::memcmp(d.data() + 16, p.pipelineCacheUUID, VK_UUID_SIZE) == 0;
}

std::vector<std::byte> loadPipelineCache(const std::string& path,
                                         const VkPhysicalDeviceProperties& device) {
  if (path.empty()) return {};
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxCacheBytes || !std::filesystem::is_regular_file(path, ec)) return {};
  // Non-blocking, and checked again once open: a FIFO put there after the check must not hold
  // the start-up forever.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return {};
  struct stat st;
  std::vector<std::byte> data;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && uintmax_t(st.st_size) == size) {
    data.resize(size);
    size_t got = 0;
    for (ssize_t n; got < size && (n = ::read(fd, data.data() + got, size - got)) > 0;) got += n;
    if (got != size) data.clear();
  }
  ::close(fd);
  if (!pipelineCacheMatches(data, device)) return {};
  return data;
}

namespace {

// The cache is replaced only where it is a regular file or nothing: a FIFO, a device or a link
// put at its name would be waited on or written through.
bool replaceable(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return errno == ENOENT;
  return S_ISREG(st.st_mode);
}

}  // namespace

void savePipelineCache(VkDevice device, VkPipelineCache cache, const std::string& path) {
  if (path.empty() || cache == VK_NULL_HANDLE || !replaceable(path)) return;
  size_t size = 0;
  if (vkGetPipelineCacheData(device, cache, &size, nullptr) != VK_SUCCESS || size == 0) return;
  std::vector<std::byte> data(size);
  if (vkGetPipelineCacheData(device, cache, &size, data.data()) != VK_SUCCESS) return;
  try {
    io::writeAtomically(path, [&](std::FILE* f) { std::fwrite(data.data(), 1, size, f); });
  } catch (const std::exception&) {
    // An unwritable cache directory costs start-up time on the next run, nothing else.
  }
}

}  // namespace lookout::gpu
