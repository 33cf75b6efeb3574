// The validation net itself must be able to catch something, or "validation is silent" means
// nothing.
#include <gtest/gtest.h>

#include "gpu_test.h"

namespace versor::gpu {
namespace {

using ValidationTest = test::GpuTest;

TEST_F(ValidationTest, AnInvalidCallIsRecorded) {
  context().validation_log().set_echo(false);
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;  // VUID-VkBufferCreateInfo-size-00912: size must be greater than 0
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  const VkResult result = vkCreateBuffer(context().device(), &info, nullptr, &buffer);
  if (result == VK_SUCCESS && buffer) vkDestroyBuffer(context().device(), buffer, nullptr);
  context().validation_log().set_echo(true);

  ASSERT_GE(context().validation_log().count(), 1u);
  // Every message is the expected one (so that clearing them hides nothing else).
  size_t named = 0;
  for (const std::string& m : context().validation_log().messages()) {
    if (m.find("VUID-VkBufferCreateInfo-size-00912") != std::string::npos)
      ++named;
    else
      ADD_FAILURE() << "unexpected validation message: " << m;
  }
  EXPECT_GE(named, 1u) << "the message names the rule that was broken";
  EXPECT_EQ(named, context().validation_log().count());
  context().validation_log().clear();  // expected messages: do not fail the test in TearDown
}

}  // namespace
}  // namespace versor::gpu
