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
    // Messages from creating the instance and device count too.
    report("validation messages while creating the suite's device");
  }
  static void TearDownTestSuite() {
    const std::shared_ptr<gpu::ValidationLog> log = context_->shared_validation_log();
    context_.reset();  // destruction reports Vulkan objects left alive, among others
    EXPECT_EQ(log->count(), 0u) << "validation messages while tearing down the suite";
    for (const std::string& m : log->messages()) ADD_FAILURE() << m;
  }
  // Nothing may be pending from before the test (a message between tests is somebody's).
  void SetUp() override { report("validation messages before the test started"); }
  void TearDown() override { expect_validation_silent(); }

  void expect_validation_silent() { report("validation reported problems"); }

  static gpu::Context& context() { return *context_; }
  // The suite's device as an application would hand it to Versor (gpu::ExternalDevice).
  static gpu::ExternalDevice adopted_device() {
    return gpu::ExternalDevice{context_->instance(), context_->physical_device(),
                               context_->device(), context_->queue(), context_->queue_family(),
                               nullptr, context_->indirect_draws()};
  }

 private:
  // Fails the current test (or suite set-up) with every message logged so far, then clears them
  // so that each is reported once.
  static void report(const char* what) {
    gpu::ValidationLog& log = context_->validation_log();
    EXPECT_EQ(log.count(), 0u) << what;
    for (const std::string& m : log.messages()) ADD_FAILURE() << m;
    log.clear();
  }

  static inline std::unique_ptr<gpu::Context> context_;
};

}  // namespace versor::test
