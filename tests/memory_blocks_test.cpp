// gpu/memory_blocks: small buffers share a few blocks without overlapping, each slice holds its
// own bytes, a slice given back is reused, and a large request gets memory of its own.
#include "support/gpu_fixture.h"
#include "vk/resources.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

namespace lookout::test {
namespace {

using MemoryBlocksTest = GpuTest;

TEST_F(MemoryBlocksTest, SmallBuffersShareBlocksWithoutOverlapping) {
  const size_t before = ctx().memoryBlocks->blockCount();
  std::vector<std::unique_ptr<gpu::Buffer>> buffers;
  for (int i = 0; i < 64; ++i)
    buffers.push_back(std::make_unique<gpu::Buffer>(
        ctx(), 16 + 4000 * (i % 5), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload));
  // 64 buffers of at most 16 KiB: one 4 MiB block of this memory type holds them all.
  EXPECT_LE(ctx().memoryBlocks->blockCount(), before + 1);
  // Each slice is its own: write a distinct byte pattern through every mapping, then check all.
  for (size_t i = 0; i < buffers.size(); ++i)
    std::memset(buffers[i]->mapped, int(i + 1), buffers[i]->size);
  for (size_t i = 0; i < buffers.size(); ++i) {
    const auto* p = static_cast<const unsigned char*>(buffers[i]->mapped);
    EXPECT_TRUE(std::all_of(p, p + buffers[i]->size, [&](unsigned char c) { return c == i + 1; }))
        << "buffer " << i << " was overwritten by a neighbour";
  }
  const VkDeviceMemory first = buffers[3]->memory.memory();
  const VkDeviceSize offset = buffers[3]->memory.offset();
  const VkDeviceSize size = buffers[3]->size;
  buffers[3].reset();  // given back: the next buffer that fits takes its place
  gpu::Buffer again(ctx(), size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
  EXPECT_EQ(again.memory.memory(), first);
  EXPECT_EQ(again.memory.offset(), offset);
}

TEST_F(MemoryBlocksTest, ALargeBufferHasMemoryOfItsOwn) {
  const gpu::Buffer a(ctx(), 2 * gpu::MemoryBlocks::kLargestSlice,
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
  const gpu::Buffer b(ctx(), 2 * gpu::MemoryBlocks::kLargestSlice,
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
  EXPECT_NE(a.memory.memory(), b.memory.memory());
  EXPECT_EQ(a.memory.offset(), 0u);
}

}  // namespace
}  // namespace lookout::test
