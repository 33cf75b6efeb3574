// KHR_materials_variants: MaterialsVariantsShoe's three variants read with their mappings,
// chosen by name or index, refused by a name or index the file does not have (the message lists
// the variants), stored in .vsr and checked by validation; a scene without variants has none to
// choose.
#include <gtest/gtest.h>

#include <string>

#include "assets.h"
#include "refusal.h"
#include "versor/error.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/material_variants.h"
#include "versor/scene/scene.h"
#include "versor/scene/vsr_format.h"

namespace versor {
namespace {

const char* kShoe = "MaterialsVariantsShoe/MaterialsVariantsShoe.gltf";

std::string error_of(const auto& call) { return test::error_message(call, ""); }

TEST(MaterialVariants, TheShoesVariantsMapItsOneShoeToThreeMaterials) {
  const auto file = test::material_model(kShoe);
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = import_gltf(file);
  ASSERT_EQ(scene.variants, (std::vector<std::string>{"midnight", "beach", "street"}));
  ASSERT_EQ(scene.instances.size(), 1u);
  const Instance& shoe = scene.instances[0];
  // The file's mappings: material 0 under variant 0, 1 under 1, 2 under 2; its own material 0.
  EXPECT_EQ(shoe.variant_materials, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(shoe.default_material, 0u);
  EXPECT_EQ(current_variant(scene), kNoVariant);
  EXPECT_EQ(find_variant(scene, "street"), 2);
  EXPECT_EQ(find_variant(scene, "1"), 1);
  select_variant(scene, find_variant(scene, "beach"));
  EXPECT_EQ(scene.instances[0].material, 1u);
  EXPECT_EQ(current_variant(scene), 1);
  select_variant(scene, 2);
  EXPECT_EQ(scene.instances[0].material, 2u);
  select_variant(scene, kNoVariant);
  EXPECT_EQ(scene.instances[0].material, 0u);
  EXPECT_EQ(current_variant(scene), kNoVariant);
  validate(scene);
}

TEST(MaterialVariants, AVariantTheSceneDoesNotHaveIsRefusedWithTheList) {
  const auto file = test::material_model(kShoe);
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = import_gltf(file);
  const std::string by_name = error_of([&] { find_variant(scene, "desert"); });
  EXPECT_NE(by_name.find("no material variant 'desert'"), std::string::npos) << by_name;
  EXPECT_NE(by_name.find("0 'midnight', 1 'beach', 2 'street'"), std::string::npos) << by_name;
  EXPECT_NE(error_of([&] { find_variant(scene, "3"); }), "");
  EXPECT_NE(error_of([&] { find_variant(scene, "-1"); }), "");
  EXPECT_NE(error_of([&] { select_variant(scene, 3); }), "");
  EXPECT_EQ(scene.instances[0].material, 0u) << "a refused variant changes nothing";
  Scene plain = make_default_scene();
  const std::string none = error_of([&] { find_variant(plain, "0"); });
  EXPECT_NE(none.find("it has none"), std::string::npos) << none;
}

TEST(MaterialVariants, VsrKeepsTheVariantsAndValidationChecksTheMappings) {
  const auto file = test::material_model(kShoe);
  VERSOR_REQUIRE_MODEL(file);
  ImportOptions encoded;
  encoded.decode_images = false;  // .vsr stores the images as the file has them
  Scene scene = import_gltf(file, encoded);
  select_variant(scene, 2);
  const Scene back = decode_vsr(encode_vsr(scene), "shoe.vsr");
  EXPECT_EQ(back.variants, scene.variants);
  ASSERT_EQ(back.instances.size(), 1u);
  EXPECT_EQ(back.instances[0].variant_materials, scene.instances[0].variant_materials);
  EXPECT_EQ(back.instances[0].default_material, 0u);
  EXPECT_EQ(back.instances[0].material, 2u);
  Scene broken = scene;
  broken.instances[0].variant_materials[1] = 7;
  EXPECT_NE(error_of([&] { validate(broken); }).find("variant material 7 does not exist"),
            std::string::npos);
  broken = scene;
  broken.variants.pop_back();
  EXPECT_NE(error_of([&] { validate(broken); }).find("3 variant materials for the scene's 2"),
            std::string::npos);
}

}  // namespace
}  // namespace versor
