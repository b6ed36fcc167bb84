// Every GPU test runs on a validated context (Khronos layer, core + synchronization) on the
// expected device, and fails on any validation or performance message it caused.
#pragma once

#include "vk/context.h"

#include <gtest/gtest.h>

#include <memory>

namespace lookout::test {

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  gpu::Context& ctx() { return *ctx_; }
  // For a test that provokes a message on purpose: the messages it expects.
  uint32_t allowedMessages = 0;

 private:
  std::unique_ptr<gpu::Context> ctx_;
};

}  // namespace lookout::test
