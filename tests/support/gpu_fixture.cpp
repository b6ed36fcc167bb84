#include "support/gpu_fixture.h"

#include <cstdlib>

namespace lookout::test {

void GpuTest::SetUp() {
  gpu::ContextOptions options = gpu::contextOptionsFromEnvironment();
  options.validation = true;  // always, whatever the environment says
  // No try/skip: a missing driver or layer must fail the run, not pass it.
  ctx_ = std::make_unique<gpu::Context>(options);
  ASSERT_TRUE(ctx_->validationEnabled());
}

void GpuTest::TearDown() {
  if (!ctx_) return;
  // Destruction is validated too (the layer reports leaked objects at vkDestroyDevice).
  std::shared_ptr<const gpu::ValidationLog> log = ctx_->sharedLog();
  ctx_.reset();
  EXPECT_EQ(log->count(), allowedMessages) << "Vulkan validation messages (printed above)";
}

}  // namespace lookout::test
