// Base fixture of every test that touches Vulkan: one context per test suite, on the device that
// VERSOR_DEVICE names (lavapipe in CI), with the Khronos validation layer and synchronization
// validation on. Any validation message during a test fails that test.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "versor/gpu/context.h"

namespace versor::test {

class GpuTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gpu::ContextOptions options;
    options.validation = true;
    options.synchronization_validation = true;
    context_ = std::make_unique<gpu::Context>(options);
  }
  static void TearDownTestSuite() {
    const size_t messages = context_->validation_log().count();
    context_.reset();  // destruction can report leaks of Vulkan objects too
    EXPECT_EQ(messages, 0u) << "validation messages while tearing down the suite";
  }
  void SetUp() override { context_->validation_log().clear(); }
  void TearDown() override { expect_validation_silent(); }

  void expect_validation_silent() {
    const auto messages = context_->validation_log().messages();
    EXPECT_EQ(context_->validation_log().count(), 0u) << "validation reported problems";
    for (const std::string& m : messages) ADD_FAILURE() << m;
    context_->validation_log().clear();
  }

  static gpu::Context& context() { return *context_; }

 private:
  static inline std::unique_ptr<gpu::Context> context_;
};

}  // namespace versor::test
