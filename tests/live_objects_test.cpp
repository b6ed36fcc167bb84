// vk/live_objects: the count `bench --soak` watches goes up by each object made and back down
// when its owner destroys it, so a leak along a path shows as a count that grows.
#include "vk/live_objects.h"
#include "support/gpu_fixture.h"
#include "vk/embedded_shaders.h"
#include "vk/memory_blocks.h"
#include "vk/resources.h"
#include "vk/vk_objects.h"

#include <optional>
#include <utility>

namespace lookout::test {
namespace {

using LiveObjects = GpuTest;

TEST_F(LiveObjects, AnObjectCountsWhileItLives) {
  const int64_t before = gpu::liveVulkanObjects();
  {
    const gpu::vk::QueryPool pool =
        gpu::makeQueryPool(ctx(), VK_QUERY_TYPE_OCCLUSION, 1, "test queries");
    EXPECT_EQ(gpu::liveVulkanObjects(), before + 1);
    const gpu::vk::ShaderModule module =
        gpu::makeShaderModule(ctx(), gpu::spirv::rasterResolveComp(), "test shader");
    EXPECT_EQ(gpu::liveVulkanObjects(), before + 2);
  }
  EXPECT_EQ(gpu::liveVulkanObjects(), before);
}

// A buffer and an image (with its view); the blocks their memory came from stay with the context.
TEST_F(LiveObjects, ResourcesCountBackDownButTheirBlocksStay) {
  const int64_t before = gpu::liveVulkanObjects();
  const size_t blocksBefore = ctx().memoryBlocks->blockCount();
  {
    const gpu::Buffer buffer(ctx(), 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
    const gpu::Image image(ctx(), 4, 4, VK_FORMAT_R8G8B8A8_UNORM,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    const int64_t blocks = int64_t(ctx().memoryBlocks->blockCount() - blocksBefore);
    EXPECT_EQ(gpu::liveVulkanObjects(), before + 3 + blocks);
  }
  const int64_t blocks = int64_t(ctx().memoryBlocks->blockCount() - blocksBefore);
  EXPECT_EQ(gpu::liveVulkanObjects(), before + blocks);
  // A large buffer's memory is its own, and goes with it.
  {
    const gpu::Buffer large(ctx(), 2 * gpu::MemoryBlocks::kLargestSlice,
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::DeviceLocal);
    EXPECT_EQ(gpu::liveVulkanObjects(), before + blocks + 2);
  }
  EXPECT_EQ(gpu::liveVulkanObjects(), before + blocks);
}

TEST_F(LiveObjects, MovingAnOwnerKeepsTheCount) {
  const int64_t before = gpu::liveVulkanObjects();
  std::optional<gpu::vk::QueryPool> moved;
  {
    gpu::vk::QueryPool pool = gpu::makeQueryPool(ctx(), VK_QUERY_TYPE_OCCLUSION, 1, "test queries");
    moved.emplace(std::move(pool));
    EXPECT_FALSE(pool);  // NOLINT(bugprone-use-after-move): a moved-from owner holds nothing
  }
  EXPECT_EQ(gpu::liveVulkanObjects(), before + 1);
  // Assigned over, the old pool is destroyed with the temporary it was swapped into.
  *moved = gpu::makeQueryPool(ctx(), VK_QUERY_TYPE_OCCLUSION, 1, "test queries");
  EXPECT_EQ(gpu::liveVulkanObjects(), before + 1);
  moved.reset();
  EXPECT_EQ(gpu::liveVulkanObjects(), before);
}

// A context without validation: instance, device and pipeline cache; none left once it is gone.
TEST(LiveObjectsContext, AContextLeavesNothingBehind) {
  gpu::ContextOptions options = gpu::contextOptionsFromEnvironment();
  options.validation = false;
  const int64_t before = gpu::liveVulkanObjects();
  {
    const gpu::Context ctx(options);
    EXPECT_EQ(gpu::liveVulkanObjects(), before + 3);
  }
  EXPECT_EQ(gpu::liveVulkanObjects(), before);
}

}  // namespace
}  // namespace lookout::test
