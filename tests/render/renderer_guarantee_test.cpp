// The strong guarantee of versor/renderer.h: a Renderer call that throws versor::Error leaves the
// Renderer drawing exactly what it drew before, to the byte. Each failure kind: render, fail,
// render again, compare. Device faults come through the seam of versor/gpu/fault_injection.h.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <thread>

#include "assets.h"
#include "gpu_test.h"
#include "versor/error.h"
#include "versor/gpu/fault_injection.h"
#include "versor/renderer.h"
#include "versor/scene/camera.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/vsr_format.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

class RendererGuaranteeTest : public test::GpuTest {
 protected:
  void TearDown() override {
    gpu::clear_faults();
    test::GpuTest::TearDown();
  }
  fs::path scratch(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("versor-guarantee-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
  }
};

constexpr VkExtent2D kSize{96, 72};

// Renders, runs `fail` (which must throw versor::Error naming `expected`), renders again: both
// pictures equal to the byte, in both lighting paths.
template <class Fail>
void expect_unchanged_after(Renderer& renderer, const std::string& expected, Fail&& fail) {
  for (render::LightingPath path :
       {render::LightingPath::forward, render::LightingPath::deferred}) {
    renderer.options().lighting = path;
    const gpu::RgbaImage before = renderer.render_image(kSize);
    try {
      fail();
      ADD_FAILURE() << "no error; expected one saying '" << expected << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
    const gpu::RgbaImage after = renderer.render_image(kSize);
    ASSERT_EQ(before.width, after.width);
    EXPECT_TRUE(before.pixels == after.pixels) << "the picture changed after: " << expected;
  }
  renderer.options().lighting = render::LightingPath::forward;
}

TEST_F(RendererGuaranteeTest, FailedLoadsKeepThePreviousScene) {
  Renderer renderer(adopted_device());
  const fs::path model = test::asset_model("Box/Box.glb");
  VERSOR_REQUIRE_MODEL(model);
  renderer.load_scene(model);  // not the built-in scene: a loaded one must survive too
  expect_unchanged_after(renderer, "/no/such/model.glb: no such file",
                         [&] { renderer.load_scene("/no/such/model.glb"); });

  // A glTF whose base-colour PNG is damaged: the decode fails during the upload.
  const fs::path source = "/usr/share/assimp/models/glTF2/BoxTextured-glTF";
  ASSERT_TRUE(fs::is_directory(source)) << "assimp-testmodels is not installed";
  const fs::path damaged = scratch("damaged-image");
  fs::create_directories(damaged);
  for (const auto& entry : fs::directory_iterator(source))
    fs::copy_file(entry.path(), damaged / entry.path().filename(),
                  fs::copy_options::overwrite_existing);
  fs::resize_file(damaged / "CesiumLogoFlat.png", 100);
  expect_unchanged_after(renderer, "CesiumLogoFlat.png",
                         [&] { renderer.load_scene(damaged / "BoxTextured.gltf"); });

  // A damaged .vsr (checksum) and one whose checksum is right but whose instance names node 9999.
  Scene scene = make_default_scene();
  std::vector<uint8_t> bytes = encode_vsr(scene);
  bytes[bytes.size() / 2] ^= 0x40;
  std::ofstream(scratch("damaged.vsr"), std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  expect_unchanged_after(renderer, "checksum mismatch",
                         [&] { renderer.load_scene(scratch("damaged.vsr")); });
  scene.instances[0].node = 9999;
  save_vsr(scratch("bad-node.vsr"), scene);
  expect_unchanged_after(renderer, "node 9999 does not exist",
                         [&] { renderer.load_scene(scratch("bad-node.vsr")); });
  fs::remove_all(scratch(""));
}

TEST_F(RendererGuaranteeTest, AnEditThatDoesNotValidateIsUndone) {
  Renderer renderer(adopted_device());
  const size_t meshes = renderer.scene().meshes.size();
  // Changes that need no upload, made since the scene went up, are what the last frame showed:
  // a failed scene_changed keeps them.
  renderer.scene().camera.camera_to_world = look_at(vec3(3.0f, 2.5f, 4.5f), vec3(0.0f));
  renderer.scene().ambient = vec3(0.2f, 0.1f, 0.05f);
  renderer.add_light(PunctualLight{"lamp", LightType::point, vec3(1.0f, 0.9f, 0.6f), 6.0f, 0.0f,
                                   0.0f, 0.7f, -1, vec3(0.0f, 2.5f, 1.5f)});
  expect_unchanged_after(renderer, "mesh 999 does not exist", [&] {
    renderer.scene().instances[0].mesh = 999;
    renderer.scene_changed();
  });
  EXPECT_EQ(renderer.scene().instances[0].mesh, 0u);  // back to the drawn scene
  expect_unchanged_after(renderer, "parent 7 is not an earlier node", [&] {
    renderer.scene().nodes.push_back(Node{});
    renderer.scene().nodes.back().parent = 7;
    renderer.scene_changed();
  });
  expect_unchanged_after(renderer, "has no triangles", [&] {
    renderer.scene().meshes[0].indices.clear();
    renderer.scene_changed();
  });
  EXPECT_EQ(renderer.scene().meshes.size(), meshes);
  EXPECT_FALSE(renderer.scene().meshes[0].indices.empty());
  // Set_scene with a scene that does not validate.
  Scene bad = make_default_scene();
  bad.lights.push_back(PunctualLight{});
  bad.lights.back().node = 42;
  expect_unchanged_after(renderer, "node 42 does not exist", [&] { renderer.set_scene(bad); });
}

TEST_F(RendererGuaranteeTest, BadCallsChangeNothing) {
  Renderer renderer(adopted_device());
  expect_unchanged_after(renderer, "parent 99 does not exist",
                         [&] { renderer.add_node("orphan", Spatial{}, 99); });
  expect_unchanged_after(renderer, "positive scale", [&] {
    renderer.add_node("flat", Spatial{quat(1, 0, 0, 0), vec3(0), 0.0f});
  });
  expect_unchanged_after(renderer, "node 99 does not exist",
                         [&] { renderer.add_light(PunctualLight{}, 99); });
  PunctualLight nan_light;
  nan_light.intensity = NAN;
  expect_unchanged_after(renderer, "not finite", [&] { renderer.add_light(nan_light); });
  expect_unchanged_after(renderer, "there is no animation 3", [&] { renderer.pose(3, 0.0f); });
  expect_unchanged_after(renderer, "size must be between 1x1", [&] {
    renderer.render_image({0, 0});
  });
  expect_unchanged_after(renderer, "size must be between 1x1", [&] {
    renderer.render_image({1u << 20, 64});
  });
  expect_unchanged_after(renderer, "a command buffer, the target image",
                         [&] { renderer.record(VK_NULL_HANDLE, TargetImage{}); });
  // The scene changed in shape without scene_changed(): refused, not read past its buffers.
  Scene& scene = renderer.scene();
  scene.instances.push_back(scene.instances[0]);
  EXPECT_THROW(renderer.render_image(kSize), Error);
  scene.instances.pop_back();
  const size_t nodes = scene.nodes.size();
  EXPECT_NO_THROW(renderer.render_image(kSize));
  EXPECT_EQ(scene.nodes.size(), nodes);
}

TEST_F(RendererGuaranteeTest, OutOfMemoryKeepsThePreviousScene) {
  Renderer renderer(adopted_device());
  const fs::path model = test::asset_model("BoxTextured/BoxTextured.glb");
  VERSOR_REQUIRE_MODEL(model);
  for (uint64_t nth : {1u, 3u, 8u}) {
    expect_unchanged_after(renderer, "VK_ERROR_OUT_OF_DEVICE_MEMORY while allocating", [&] {
      gpu::inject_fault(gpu::FaultSite::allocation, nth, VK_ERROR_OUT_OF_DEVICE_MEMORY);
      renderer.load_scene(model);
    });
  }
  expect_unchanged_after(renderer, "VK_ERROR_OUT_OF_HOST_MEMORY while submitting", [&] {
    gpu::inject_fault(gpu::FaultSite::submission, 2, VK_ERROR_OUT_OF_HOST_MEMORY);
    renderer.load_scene(model);
  });
  expect_unchanged_after(renderer, "VK_ERROR_OUT_OF_DEVICE_MEMORY while allocating", [&] {
    gpu::inject_fault(gpu::FaultSite::allocation, 2, VK_ERROR_OUT_OF_DEVICE_MEMORY);
    renderer.render_image({130, 90});  // new targets for a new size
  });
  gpu::clear_faults();
  EXPECT_NO_THROW(renderer.load_scene(model));  // and it still works
  EXPECT_NO_THROW(renderer.render_image({130, 90}));
}

TEST_F(RendererGuaranteeTest, ALostDeviceRefusesEveryCallAtOnce) {
  Renderer renderer(adopted_device());
  renderer.render_image(kSize);
  gpu::inject_fault(gpu::FaultSite::submission, 1, VK_ERROR_DEVICE_LOST);
  std::string first;
  try {
    renderer.render_image(kSize);
    FAIL() << "no error";
  } catch (const Error& e) {
    first = e.what();
  }
  EXPECT_NE(first.find("the Vulkan device was lost"), std::string::npos) << first;
  EXPECT_NE(first.find("VK_ERROR_DEVICE_LOST while submitting rendering scene"), std::string::npos)
      << first;
  const auto same = [&](auto&& call) {
    try {
      call();
      ADD_FAILURE() << "no error after the device was lost";
    } catch (const Error& e) {
      EXPECT_EQ(first, e.what());
    }
  };
  same([&] { renderer.render_image(kSize); });
  same([&] { renderer.set_scene(make_default_scene()); });
  same([&] { renderer.scene_changed(); });
  same([&] { renderer.load_scene("/no/such/file.glb"); });
  same([&] { renderer.add_node("n", Spatial{}); });
  same([&] { renderer.add_light(PunctualLight{}); });
  same([&] { renderer.record(VK_NULL_HANDLE, TargetImage{}); });
}

TEST_F(RendererGuaranteeTest, TwoRenderersOnTwoThreadsDrawWhatEachDrawsAlone) {
  const fs::path model = test::asset_model("Duck/Duck.glb");
  VERSOR_REQUIRE_MODEL(model);
  // Both on the suite's device, sharing its queue: the application's lock guards it.
  std::mutex queue_lock;
  gpu::ExternalDevice shared = adopted_device();
  shared.queue_mutex = &queue_lock;
  Renderer a(shared), b(shared);
  b.load_scene(model);
  b.options().lighting = render::LightingPath::deferred;
  const gpu::RgbaImage alone_a = a.render_image(kSize), alone_b = b.render_image({80, 60});
  std::vector<gpu::RgbaImage> from_a, from_b;
  std::thread ta([&] {
    for (int i = 0; i < 6; ++i) from_a.push_back(a.render_image(kSize));
  });
  std::thread tb([&] {
    for (int i = 0; i < 6; ++i) from_b.push_back(b.render_image({80, 60}));
  });
  ta.join();
  tb.join();
  for (const auto& image : from_a) EXPECT_TRUE(image.pixels == alone_a.pixels);
  for (const auto& image : from_b) EXPECT_TRUE(image.pixels == alone_b.pixels);
}

}  // namespace
}  // namespace versor
