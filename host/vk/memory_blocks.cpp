#include "vk/memory_blocks.h"

#include "vk/check.h"
#include "vk/context.h"
#include "vk/debug_utils.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>

#include <cstring>
#include <iterator>
#include <utility>

namespace lookout::gpu {

DeviceAllocation::~DeviceAllocation() {
  if (owner_) owner_->release(block_, offset_, size_);
}

void DeviceAllocation::swap(DeviceAllocation& o) noexcept {
  std::swap(owner_, o.owner_);
  std::swap(block_, o.block_);
  std::swap(own_, o.own_);
  std::swap(memory_, o.memory_);
  std::swap(offset_, o.offset_);
  std::swap(size_, o.size_);
  std::swap(mapped_, o.mapped_);
}

namespace {

// Every page of [p, p + size) resident and writable now: the kernel faults them in one call
// (MADV_POPULATE_WRITE, Linux 5.14) without writing them again; else a write of every byte.
void makeResident(void* p, VkDeviceSize size) {
  const uintptr_t page = uintptr_t(sysconf(_SC_PAGESIZE));
  const uintptr_t first = uintptr_t(p) & ~(page - 1);
  const uintptr_t end = (uintptr_t(p) + size + page - 1) & ~(page - 1);
#ifdef MADV_POPULATE_WRITE
  if (madvise(reinterpret_cast<void*>(first), end - first, MADV_POPULATE_WRITE) == 0) return;
#endif
  std::memset(p, 0, size);
}

}  // namespace

MemoryBlocks::MemoryBlocks(const Context& ctx, bool touch)
    : ctx_(ctx), device_(ctx.device), touch_(touch) {}

vk::DeviceMemory MemoryBlocks::allocateMemory(VkDeviceSize size, uint32_t type, bool hostVisible,
                                              void** mapped, const std::string& name) const {
  VkMemoryAllocateInfo info = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = size;
  info.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(device_, &info, nullptr, &memory));
  vk::DeviceMemory owned = adopt<vk::DeviceMemory>(device_, memory);
  nameObject(ctx_, VK_OBJECT_TYPE_DEVICE_MEMORY, memory, name);
  // Mapped once, for as long as the memory lives (unmapped implicitly when it is freed).
  if (hostVisible) VK_CHECK(vkMapMemory(device_, memory, 0, VK_WHOLE_SIZE, 0, mapped));
  if (hostVisible && touch_) makeResident(*mapped, size);  // resident now, not frame by frame
  return owned;
}

bool MemoryBlocks::carve(Block& b, VkDeviceSize size, VkDeviceSize alignment,
                         VkDeviceSize& offset) {
  for (auto it = b.free.begin(); it != b.free.end(); ++it) {
    const VkDeviceSize start = (it->first + alignment - 1) / alignment * alignment;
    const VkDeviceSize end = it->first + it->second;
    if (start + size > end) continue;
    const VkDeviceSize before = start - it->first;
    const VkDeviceSize freeStart = it->first;
    b.free.erase(it);
    if (before > 0) b.free.emplace(freeStart, before);
    if (start + size < end) b.free.emplace(start + size, end - start - size);
    offset = start;
    return true;
  }
  return false;
}

DeviceAllocation MemoryBlocks::allocate(const VkMemoryRequirements& req, uint32_t type,
                                        bool hostVisible, bool image) {
  DeviceAllocation a;
  if (req.size > kLargestSlice) {
    a.own_ = allocateMemory(req.size, type, hostVisible, &a.mapped_,
                            std::string("memory of one ") + (image ? "image" : "buffer"));
    a.memory_ = a.own_;
    return a;
  }
  const VkDeviceSize alignment = req.alignment ? req.alignment : 1;
  std::lock_guard lock(mutex_);
  size_t index = 0;
  VkDeviceSize offset = 0;
  for (; index < blocks_.size(); ++index) {
    Block& b = blocks_[index];
    if (b.type == type && b.image == image && carve(b, req.size, alignment, offset)) break;
  }
  if (index == blocks_.size()) {
    Block b;
    b.memory = allocateMemory(
        kBlockBytes, type, hostVisible, &b.mapped,
        "memory block " + std::to_string(index) + (image ? " (images)" : " (buffers)"));
    b.type = type;
    b.image = image;
    b.free.emplace(0, kBlockBytes);
    carve(b, req.size, alignment, offset);  // a fresh block holds any slice
    blocks_.push_back(std::move(b));
  }
  const Block& b = blocks_[index];
  a.owner_ = this;
  a.block_ = index;
  a.memory_ = b.memory;
  a.offset_ = offset;
  a.size_ = req.size;
  a.mapped_ = b.mapped ? static_cast<char*>(b.mapped) + offset : nullptr;
  return a;
}

void MemoryBlocks::release(size_t block, VkDeviceSize offset, VkDeviceSize size) {
  std::lock_guard lock(mutex_);
  auto& free = blocks_[block].free;
  auto next = free.lower_bound(offset);
  if (next != free.end() && offset + size == next->first) {  // merge with the next piece
    size += next->second;
    next = free.erase(next);
  }
  if (next != free.begin()) {  // and with the previous one
    auto prev = std::prev(next);
    if (prev->first + prev->second == offset) {
      prev->second += size;
      return;
    }
  }
  free.emplace(offset, size);
}

size_t MemoryBlocks::blockCount() const {
  std::lock_guard lock(mutex_);
  return blocks_.size();
}

}  // namespace lookout::gpu
