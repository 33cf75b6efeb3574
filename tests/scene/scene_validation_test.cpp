// validate(Scene), the one check of a scene: every index, count and number a later stage relies on
// is refused with a message naming the object and the problem, on the built-in scene and on a
// skinned, animated model; and a .vsr file with a valid checksum carrying such a scene is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "assets.h"
#include "refusal.h"
#include "versor/error.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/scene.h"
#include "versor/scene/vsr_format.h"

namespace versor {
namespace {

struct Damage {
  const char* expected;  // words the refusal must contain
  std::function<void(Scene&)> apply;
};

void expect_refused(const Scene& good, const std::vector<Damage>& damages) {
  ASSERT_EQ(test::refusal(good), "accepted");
  for (const Damage& d : damages) {
    Scene bad = good;
    d.apply(bad);
    const std::string message = test::refusal(bad);
    EXPECT_NE(message.find(d.expected), std::string::npos) << d.expected << " <- " << message;
    // The same scene in a .vsr file whose checksum is right is refused by the reader too.
    try {
      decode_vsr(encode_vsr(bad), "damaged.vsr");
      ADD_FAILURE() << "a .vsr with " << d.expected << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("damaged.vsr: ", 0), 0u) << e.what();
    }
  }
}

TEST(SceneValidation, EveryIndexAndNumberOfTheBuiltInSceneIsChecked) {
  Scene scene = make_default_scene();
  Node node;
  node.name = "pivot";
  scene.nodes.push_back(node);
  SceneCamera camera;
  camera.name = "cam";
  camera.node = 0;
  scene.cameras.push_back(camera);
  scene.lights.push_back(PunctualLight{});
  scene.lights.back().name = "lamp";
  scene.lights.back().node = 0;
  scene.instances[0].node = 0;
  expect_refused(
      scene,
      {
          {"instance '", [](Scene& s) { s.instances[0].mesh = 9999; }},
          {"material 77 does not exist", [](Scene& s) { s.instances[0].material = 77; }},
          {"node 9999 does not exist", [](Scene& s) { s.instances[0].node = 9999; }},
          {"node -2 does not exist", [](Scene& s) { s.instances[0].node = -2; }},
          {"skin -2 does not exist", [](Scene& s) { s.instances[0].skin = -2; }},
          {"skin 0 does not exist", [](Scene& s) { s.instances[0].skin = 0; }},
          {"parent 0 is not an earlier node", [](Scene& s) { s.nodes[0].parent = 0; }},
          {"camera 5 does not exist", [](Scene& s) { s.nodes[0].camera = 5; }},
          {"light 5 does not exist", [](Scene& s) { s.nodes[0].light = 5; }},
          {"camera 'cam': node 3 does not exist", [](Scene& s) { s.cameras[0].node = 3; }},
          {"light 'lamp': node 3 does not exist", [](Scene& s) { s.lights[0].node = 3; }},
          {"light 'lamp': a colour", [](Scene& s) { s.lights[0].intensity = NAN; }},
          {"range -1", [](Scene& s) { s.lights[0].range = -1.0f; }},
          {"field of view", [](Scene& s) { s.camera.fov_y = 0.0f; }},
          {"near plane", [](Scene& s) { s.cameras[0].camera.near_plane = -1.0f; }},
          {"rotation is not a unit quaternion",
           [](Scene& s) { s.nodes[0].local.rotation = quat(2, 0, 0, 0); }},
          {"scale", [](Scene& s) { s.instances[0].node_to_world.scale = 0.0f; }},
          {"position is not finite", [](Scene& s) { s.nodes[0].world.position.x = INFINITY; }},
          {"texture 12 does not exist",
           [](Scene& s) { s.materials[0].base_color_texture.texture = 12; }},
          {"samples TEXCOORD_4", [](Scene& s) { s.materials[0].normal_texture.uv_set = 4; }},
          {"a factor is not finite", [](Scene& s) { s.materials[0].shininess = NAN; }},
          {"has no triangles", [](Scene& s) { s.meshes[0].indices.clear(); }},
          {"the default light or the ambient colour", [](Scene& s) { s.ambient.y = NAN; }},
      });
}

TEST(SceneValidation, SkinsTexturesAndAnimationsOfARealModelAreChecked) {
  const auto file = test::asset_model("BoxAnimated/BoxAnimated.gltf");
  const auto skinned = test::asset_model("RiggedSimple/RiggedSimple.glb");
  const auto textured = test::asset_model("BoxTextured/BoxTextured.glb");
  VERSOR_REQUIRE_MODEL(file);
  VERSOR_REQUIRE_MODEL(skinned);
  VERSOR_REQUIRE_MODEL(textured);
  ImportOptions options;
  options.decode_images = false;
  expect_refused(import_gltf(file, options),
                 {
                     {"channel 0: node 99 does not exist",
                      [](Scene& s) { s.animations[0].channels[0].node = 99; }},
                     {"a value is not finite",
                      [](Scene& s) { s.animations[0].channels[0].values[0].x = NAN; }},
                     {"time range", [](Scene& s) { s.animations[0].end = -5.0f; }},
                 });
  expect_refused(
      import_gltf(skinned, options),
      {
          {"has no joints",
           [](Scene& s) {
             s.skins[0].joints.clear();
             s.skins[0].inverse_bind.clear();
           }},
          {"joint node 4242 does not exist", [](Scene& s) { s.skins[0].joints[0] = 4242; }},
          {"one inverse bind transform per joint",
           [](Scene& s) { s.skins[0].inverse_bind.pop_back(); }},
          {"names joint",
           [](Scene& s) {
             for (Mesh& m : s.meshes)
               if (m.skinned()) m.influences[0].joints[0].x = 999;
           }},
      });
  expect_refused(
      import_gltf(textured, options),
      {
          {"image 9 does not exist", [](Scene& s) { s.textures[0].image = 9; }},
          {"sampler 9 does not exist", [](Scene& s) { s.textures[0].sampler = 9; }},
          {"has no data", [](Scene& s) { s.images[0].encoded.clear(); }},
          {"which mesh",
           [](Scene& s) { s.materials[s.instances[0].material].base_color_texture.uv_set = 1; }},
      });
}

}  // namespace
}  // namespace versor
