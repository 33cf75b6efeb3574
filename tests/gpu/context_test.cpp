#include "versor/gpu/context.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "gpu_test.h"
#include "refusal.h"
#include "versor/error.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/image.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {
namespace {

using ContextTest = test::GpuTest;

TEST_F(ContextTest, RunsOnLavapipeWithValidation) {
  EXPECT_TRUE(context().validation_enabled());
  EXPECT_EQ(context().properties().deviceType, VK_PHYSICAL_DEVICE_TYPE_CPU)
      << context().device_description();
  EXPECT_NE(context().device_name().find("llvmpipe"), std::string::npos);
  EXPECT_GE(context().properties().apiVersion, VK_API_VERSION_1_3);
}

TEST_F(ContextTest, UnknownDeviceRequestListsTheDevices) {
  ContextOptions options;
  options.device = "no-such-gpu";
  const std::string message =
      test::error_message([&] { Context unused(options); }, "expected an error");
  EXPECT_NE(message.find("no usable Vulkan device matches 'no-such-gpu'"), std::string::npos)
      << message;
  EXPECT_NE(message.find("llvmpipe"), std::string::npos) << message;
}

TEST_F(ContextTest, DeviceIndexSelectsThatDevice) {
  ContextOptions options;
  options.device = "0";
  options.validation = true;
  std::shared_ptr<ValidationLog> log;
  {
    Context by_index(options);
    log = by_index.shared_validation_log();
    EXPECT_FALSE(by_index.device_name().empty());
    EXPECT_TRUE(by_index.validation_enabled());
    // Some work on it, so that the layer has something to look at.
    submit_and_wait(by_index, "an empty submission", [](VkCommandBuffer) {});
  }
  EXPECT_EQ(log->count(), 0u);  // including what destruction reports
  for (const std::string& m : log->messages()) ADD_FAILURE() << m;
}

TEST_F(ContextTest, ErrorsNameTheResultAndTheTask) {
  try {
    VK_CHECK(VK_ERROR_OUT_OF_DEVICE_MEMORY, "uploading the test mesh");
    FAIL();
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << message;
    EXPECT_NE(message.find("while uploading the test mesh"), std::string::npos) << message;
    EXPECT_NE(message.find("context_test.cpp"), std::string::npos) << message;
  }
  EXPECT_EQ(vk_result_name(static_cast<VkResult>(-123456)), "VkResult(-123456)");
}

TEST_F(ContextTest, AllocatorCountsLiveAllocations) {
  const MemoryStats before = context().allocator().stats();
  {
    Buffer a(context(), 1024, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::upload, "a");
    Buffer b(context(), 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::readback, "b");
    EXPECT_NE(a.mapped(), nullptr);
    EXPECT_NE(b.mapped(), nullptr);
    const MemoryStats during = context().allocator().stats();
    EXPECT_EQ(during.live_allocations, before.live_allocations + 2);
    EXPECT_GE(during.live_bytes, before.live_bytes + 1024 + 4096);
    Buffer moved = std::move(a);
    EXPECT_EQ(context().allocator().stats().live_allocations, before.live_allocations + 2);
  }
  EXPECT_EQ(context().allocator().stats().live_allocations, before.live_allocations);
  EXPECT_EQ(context().allocator().stats().live_bytes, before.live_bytes);
}

TEST_F(ContextTest, ImpossibleImageIsRefusedWithAClearMessage) {
  ImageDesc desc;
  desc.extent = {1u << 20, 16};
  desc.format = VK_FORMAT_R8G8B8A8_SRGB;
  desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  desc.name = "huge target";
  try {
    Image image(context(), desc);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("cannot create image huge target (1048576x16 VK_FORMAT_R8G8B8A8_SRGB)"),
              std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace versor::gpu
