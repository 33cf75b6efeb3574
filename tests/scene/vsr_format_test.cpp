#include "versor/scene/vsr_format.h"
#include "hemisphere_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <numeric>
#include <span>

#include "assets.h"
#include "refusal.h"
#include "versor/error.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/hemisphere.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"

namespace versor {
namespace {

double angle_degrees(const vec3& a, const vec3& b) {
  const glm::dvec3 x(a), y(b);
  return glm::degrees(std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)));
}

// The reference NORMAL/TANGENT directions a compact file stores octahedrally: within 0.01 degrees
// (math/octahedral_test.cpp), the handedness exact. Returns the worst angle.
double expect_near_reference_frames(const Mesh& x, const Mesh& y) {
  double worst = 0.0;
  EXPECT_EQ(x.reference_normals.size(), y.reference_normals.size()) << x.name;
  EXPECT_EQ(x.reference_tangents.size(), y.reference_tangents.size()) << x.name;
  for (size_t v = 0; v < std::min(x.reference_normals.size(), y.reference_normals.size()); ++v)
    worst = std::max(worst, angle_degrees(x.reference_normals[v], y.reference_normals[v]));
  for (size_t v = 0; v < std::min(x.reference_tangents.size(), y.reference_tangents.size()); ++v) {
    worst = std::max(worst,
                     angle_degrees(vec3(x.reference_tangents[v]), vec3(y.reference_tangents[v])));
    EXPECT_EQ(x.reference_tangents[v].w, y.reference_tangents[v].w) << x.name << " vertex " << v;
  }
  EXPECT_LE(worst, 0.01) << x.name;
  return worst;
}

enum class Reference { exact, octahedral };

void expect_same_meshes(const Scene& a, const Scene& b, Reference reference = Reference::exact) {
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    const Mesh &x = a.meshes[m], &y = b.meshes[m];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.positions, y.positions);
    EXPECT_EQ(x.uv_sets, y.uv_sets);
    for (size_t set = 0; set < kInfluenceSetCount; ++set) {
      EXPECT_EQ(x.influences[set].joints, y.influences[set].joints);
      EXPECT_EQ(x.influences[set].weights, y.influences[set].weights);
    }
    EXPECT_EQ(x.indices, y.indices);
    if (reference == Reference::exact) {
      EXPECT_EQ(x.reference_normals, y.reference_normals);
      EXPECT_EQ(x.reference_tangents, y.reference_tangents);
    } else {
      expect_near_reference_frames(x, y);
    }
    ASSERT_EQ(x.tangent_frames.size(), y.tangent_frames.size());
    for (size_t v = 0; v < x.tangent_frames.size(); ++v) {
      EXPECT_EQ(x.tangent_frames[v].rotation,
                y.tangent_frames[v].rotation);  // bit for bit: signs matter
      EXPECT_EQ(x.tangent_frames[v].handedness, y.tangent_frames[v].handedness);
    }
  }
}

// The scene as a .vsr of `format` holds it: compact meshes as the GPU decodes them (the
// reference frames, octahedral there, are compared within their bound).
Scene as_stored(Scene scene, VertexFormat format) {
  if (format == VertexFormat::compact)
    for (Mesh& mesh : scene.meshes) mesh = decode_compact_vertices(mesh, compact_vertices(mesh));
  return scene;
}

Reference reference_of(VertexFormat format) {
  return format == VertexFormat::compact ? Reference::octahedral : Reference::exact;
}

std::string decode_error(std::vector<uint8_t> bytes) {
  return test::error_message([&] { decode_vsr(bytes, "test.vsr"); });
}

TEST(VsrFormat, DefaultSceneRoundTrips) {
  const Scene scene = make_default_scene();
  for (const VertexFormat format : {VertexFormat::compact, VertexFormat::float32}) {
    SCOPED_TRACE(to_string(format));
    const Scene back = decode_vsr(encode_vsr(scene, format), "default.vsr");
    expect_same_meshes(as_stored(scene, format), back, reference_of(format));
    ASSERT_EQ(back.instances.size(), scene.instances.size());
    EXPECT_EQ(back.instances[1].node_to_world.rotation, scene.instances[1].node_to_world.rotation);
    EXPECT_EQ(back.materials[2].checker_contrast, scene.materials[2].checker_contrast);
    EXPECT_EQ(back.camera.camera_to_world.position, scene.camera.camera_to_world.position);
    // A file read back and written again holds the same values (a compact quaternion whose two
    // largest components are equal has two codes that decode to the same bits; either may come
    // back).
    expect_same_meshes(back, decode_vsr(encode_vsr(back, format), "again.vsr"));
  }
  // The compact file is the smaller: 16 bytes per vertex instead of 32 + 8.
  EXPECT_LT(encode_vsr(scene).size(), encode_vsr(scene, VertexFormat::float32).size());
}

uint64_t fnv1a(std::span<const uint8_t> bytes) {
  uint64_t hash = 14695981039346656037ull;
  for (const uint8_t b : bytes) hash = (hash ^ b) * 1099511628211ull;
  return hash;
}

uint64_t sum(std::initializer_list<uint64_t> parts) {
  return std::accumulate(parts.begin(), parts.end(), uint64_t(0));
}

template <class T>
T stored(const std::vector<uint8_t>& bytes, size_t at) {
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof(T));
  return value;
}

// A scene small enough to state every number of: one triangle with two UV sets and colours, one
// material sampling TEXCOORD_1, a texture, a sampler, an image, a node with a camera and a light,
// an instance with one GPU copy, points, an animation.
Scene stated_scene() {
  Scene scene;
  scene.name = "stated";
  Mesh& m = scene.meshes.emplace_back();
  m.name = "tri";
  m.positions = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0)};
  m.tangent_frames = {TangentFrame{quat(1, 0, 0, 0), 1.0f},
                      TangentFrame{quat(0.8f, 0.6f, 0, 0), 1.0f},
                      TangentFrame{quat(0, 0, 1, 0), -1.0f}};
  m.uv_sets[0] = {vec2(0, 0), vec2(1, 0), vec2(0, 1)};
  m.uv_sets[1] = {vec2(0.5f, 0.25f), vec2(0.75f, 0.25f), vec2(0.5f, 0.5f)};
  m.colors.assign(3, vec4(0.25f, 0.5f, 0.75f, 1.0f));
  m.reference_normals.assign(3, vec3(0, 0, 1));
  m.reference_tangents = {vec4(1, 0, 0, 1), vec4(1, 0, 0, 1), vec4(1, 0, 0, -1)};
  m.indices = {0, 1, 2};
  Material& material = scene.materials.emplace_back();
  material.name = "paint";
  material.base_color = vec3(0.125f, 0.25f, 0.375f);
  material.opacity = 0.5f;
  material.base_color_texture =
      TextureRef{0, 1, TextureTransform{vec2(0.25f, 0.5f), 0.125f, vec2(2.0f, 4.0f)}};
  material.metallic = 0.75f;
  material.roughness = 0.25f;
  material.alpha_mode = AlphaMode::mask;
  material.alpha_cutoff = 0.375f;
  material.pattern = NormalPattern::bumps;
  material.pattern_cells = 6.0f;
  material.double_sided = true;
  material.unlit = true;
  scene.textures.push_back(Texture{0, 0});
  scene.samplers.push_back(Sampler{Filter::nearest, Filter::linear, false, Filter::nearest,
                                   Wrap::clamp_to_edge, Wrap::mirrored_repeat});
  ImageData& image = scene.images.emplace_back();
  image.name = "tiny.png";
  image.encoded = {1, 2, 3, 4, 5};
  const Spatial placed{quat(1, 0, 0, 0), vec3(1, 2, 3), 2.0f};
  Node& node = scene.nodes.emplace_back();
  node.name = "root";
  node.local = node.world = placed;
  node.camera = 0;
  node.light = 0;
  node.rest.translation = vec3(1, 2, 3);
  node.rest.scale = vec3(2.0f);
  Instance& instance = scene.instances.emplace_back(Instance{"tri", 0, 0, placed, 0});
  instance.copies.push_back(Spatial{quat(1, 0, 0, 0), vec3(0, 0, 5), 1.0f});
  PointsOrLines& points = scene.points_and_lines.emplace_back();
  points.name = "dots";
  points.positions = {vec3(0, 0, 0), vec3(1, 1, 1)};
  points.indices = {0, 1};
  points.node = 0;
  SceneCamera& camera = scene.cameras.emplace_back();
  camera.name = "eye";
  camera.node = 0;
  camera.camera.camera_to_world.position = vec3(0, 0, 4);
  camera.camera.fov_y = 0.5f;
  camera.camera.near_plane = 0.25f;
  camera.camera.far_plane = 50.0f;
  camera.aspect_ratio = 1.5f;
  PunctualLight& light = scene.lights.emplace_back();
  light.name = "lamp";
  light.type = LightType::spot;
  light.color = vec3(1.0f, 0.5f, 0.25f);
  light.intensity = 3.0f;
  light.range = 10.0f;
  light.inner_cone = 0.25f;
  light.outer_cone = 0.5f;
  light.node = 0;
  light.position = vec3(1, 2, 3);
  Animation& animation = scene.animations.emplace_back();
  animation.name = "move";
  animation.end = 1.0f;
  animation.channels.push_back(AnimationChannel{0,
                                                AnimationPath::translation,
                                                Interpolation::step,
                                                {0.0f, 1.0f},
                                                {vec4(1, 2, 3, 0), vec4(2, 2, 3, 0)},
                                                {},
                                                0});
  scene.camera.fov_y = 0.75f;
  scene.ambient = vec3(0.0625f);
  scene.shading = ShadingModel::pbr;
  return scene;
}

// The stated scene as a float file: the header and the size are what the layout of
// vsr_format.h gives.
TEST(VsrFormat, StatedSceneHasTheLayoutsSize) {
  const std::vector<uint8_t> bytes = encode_vsr(stated_scene(), VertexFormat::float32);
  // Strings and arrays are an 8-byte count and the elements, lists of records an 8-byte count
  // and the records; spatials are 32 bytes, enumerations and bools 4.
  const uint64_t mesh_bytes = sum({
      8 + 3,                        // name
      4,                            // vertex format
      2 * (8 + 3 * 16),             // positions with handedness, frames
      2 * (8 + 3 * 8) + 2 * 8,      // four UV sets, two of them empty
      8 + 3 * 16,                   // colours
      4 * 8,                        // no skin influences
      4,                            // reference frame encoding
      (8 + 3 * 12) + (8 + 3 * 16),  // NORMAL, TANGENT
      4 + (8 + 3 * 2),              // 16-bit indices
      8 + 8,                        // no morph targets, no weights
  });
  const uint64_t texture_ref_bytes = 4 + 4 + 8 + 4 + 8;
  const uint64_t material_bytes = sum({
      8 + 5,                  // name
      16,                     // colour and opacity
      6 * texture_ref_bytes,  // base colour, normal, metallic-roughness, ... anisotropy
      4 * 4 + 12,             // normal scale, metallic, roughness, occlusion; emissive
      4 + 3 * 4,              // alpha mode, cutoff, anisotropy strength and rotation
      3 * 4,                  // specular, shininess, normal strength
      4 + 2 * 4 + 4 + 4,      // pattern, cells, checker contrast, double-sided, unlit
      2 * 4 + 12 + 2 * texture_ref_bytes,      // ior, specular factor and colour, their textures
      3 * 4 + 3 * texture_ref_bytes,           // clearcoat factor, roughness, normal scale, textures
      12 + 4 + 2 * texture_ref_bytes,          // sheen colour, roughness, their textures
      4 + texture_ref_bytes,                   // transmission and its texture
      3 * 4 + 12 + texture_ref_bytes,          // volume, dispersion, the thickness texture
      4 * 4 + 2 * texture_ref_bytes,           // iridescence and its textures
  });
  const uint64_t node_bytes = (8 + 4) + 4 + 2 * 32 + 3 * 4 + (12 + 16 + 12) + 8;
  // name, mesh, material, spatial, node, skin, variant materials (none), default material, copies
  const uint64_t instance_bytes = (8 + 3) + 4 + 4 + 32 + 4 + 4 + 8 + 4 + (8 + 32);
  const uint64_t points_bytes = (8 + 4) + 4 + (8 + 2 * 12) + 8 + (8 + 2 * 4) + 4 + 4 + 32 + 8;
  const uint64_t camera_bytes = 32 + 5 * 4;
  const uint64_t light_bytes = (8 + 4) + 4 + 12 + 4 * 4 + 4 + 12 + 12;
  const uint64_t channel_bytes = 4 + 4 + 4 + (8 + 2 * 4) + (8 + 2 * 16) + 8 + 4;
  const uint64_t payload = sum({
      8 + 6,                                    // scene name
      8 + mesh_bytes,                           // meshes
      8,                                        // the mesh's levels of detail: none
      8 + material_bytes,                       // materials
      8 + 8,                                    // textures
      8 + 24,                                   // samplers
      8 + (8 + 8) + (8 + 5),                    // images
      8 + node_bytes,                           // nodes
      8 + instance_bytes,                       // instances
      8 + points_bytes,                         // points and lines
      8 + (8 + 3) + 4 + camera_bytes + 4,       // cameras
      8 + light_bytes,                          // lights
      8,                                        // skins: none
      8 + (8 + 4) + 4 + 4 + 8 + channel_bytes,  // animations
      8,                                        // material variants: none
      camera_bytes + 12 + 12 + 12 + 4,          // view camera, default light, ambient, shading
  });
  // 1583 before materials stored their unlit flag (4 bytes), 1587 before the layers (244 bytes),
  // 1831 before the material variants (20 bytes), 1851 before transmission and volume (84 bytes),
  // 1935 before iridescence (72 bytes)
  EXPECT_EQ(payload, 2007u);
  ASSERT_EQ(bytes.size(), 32 + payload);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 8), "VERSOR\r\n");
  EXPECT_EQ(stored<uint32_t>(bytes, 8), kVsrVersion);
  EXPECT_EQ(stored<uint32_t>(bytes, 12), 0u);
  EXPECT_EQ(stored<uint64_t>(bytes, 16), payload);
  EXPECT_EQ(stored<uint64_t>(bytes, 24), fnv1a(std::span<const uint8_t>(bytes).subspan(32)));
}

// The stated scene as a float file (whose vertices are kept exactly) and back: every field read
// back is the number stated_scene gave it.
TEST(VsrFormat, StatedSceneReadsBackAsStated) {
  const Scene s = decode_vsr(encode_vsr(stated_scene(), VertexFormat::float32), "stated.vsr");
  EXPECT_EQ(s.name, "stated");
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.name, "tri");
  EXPECT_EQ(m.positions, (std::vector<vec3>{vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0)}));
  ASSERT_EQ(m.tangent_frames.size(), 3u);
  EXPECT_EQ(m.tangent_frames[1].rotation, quat(0.8f, 0.6f, 0, 0));
  EXPECT_EQ(m.tangent_frames[2].rotation, quat(0, 0, 1, 0));
  EXPECT_EQ(m.tangent_frames[0].handedness, 1.0f);
  EXPECT_EQ(m.tangent_frames[2].handedness, -1.0f);
  EXPECT_EQ(m.uv_sets[0], (std::vector<vec2>{vec2(0, 0), vec2(1, 0), vec2(0, 1)}));
  EXPECT_EQ(m.uv_sets[1],
            (std::vector<vec2>{vec2(0.5f, 0.25f), vec2(0.75f, 0.25f), vec2(0.5f, 0.5f)}));
  EXPECT_TRUE(m.uv_sets[2].empty());
  EXPECT_TRUE(m.uv_sets[3].empty());
  EXPECT_EQ(m.colors, std::vector<vec4>(3, vec4(0.25f, 0.5f, 0.75f, 1.0f)));
  EXPECT_FALSE(m.skinned());
  EXPECT_EQ(m.reference_normals, std::vector<vec3>(3, vec3(0, 0, 1)));
  EXPECT_EQ(m.reference_tangents[2], vec4(1, 0, 0, -1));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
  ASSERT_EQ(s.levels_of_detail.size(), 1u);
  EXPECT_TRUE(s.levels_of_detail[0].empty());

  ASSERT_EQ(s.materials.size(), 1u);
  const Material& material = s.materials[0];
  EXPECT_EQ(material.name, "paint");
  EXPECT_EQ(material.base_color, vec3(0.125f, 0.25f, 0.375f));
  EXPECT_EQ(material.opacity, 0.5f);
  EXPECT_EQ(material.base_color_texture.texture, 0);
  EXPECT_EQ(material.base_color_texture.uv_set, 1u);
  EXPECT_EQ(material.base_color_texture.transform.offset, vec2(0.25f, 0.5f));
  EXPECT_EQ(material.base_color_texture.transform.rotation, 0.125f);
  EXPECT_EQ(material.base_color_texture.transform.scale, vec2(2.0f, 4.0f));
  EXPECT_EQ(material.normal_texture.texture, -1);
  EXPECT_EQ(material.metallic, 0.75f);
  EXPECT_EQ(material.roughness, 0.25f);
  EXPECT_EQ(material.alpha_mode, AlphaMode::mask);
  EXPECT_EQ(material.alpha_cutoff, 0.375f);
  EXPECT_EQ(material.pattern, NormalPattern::bumps);
  EXPECT_EQ(material.pattern_cells, 6.0f);
  EXPECT_TRUE(material.double_sided);
  EXPECT_TRUE(material.unlit);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].image, 0u);
  EXPECT_EQ(s.textures[0].sampler, 0);
  ASSERT_EQ(s.samplers.size(), 1u);
  EXPECT_EQ(s.samplers[0].mag, Filter::nearest);
  EXPECT_EQ(s.samplers[0].min, Filter::linear);
  EXPECT_FALSE(s.samplers[0].mipmaps);
  EXPECT_EQ(s.samplers[0].mip, Filter::nearest);
  EXPECT_EQ(s.samplers[0].wrap_u, Wrap::clamp_to_edge);
  EXPECT_EQ(s.samplers[0].wrap_v, Wrap::mirrored_repeat);
  ASSERT_EQ(s.images.size(), 1u);
  EXPECT_EQ(s.images[0].name, "tiny.png");
  EXPECT_EQ(s.images[0].encoded, (std::vector<uint8_t>{1, 2, 3, 4, 5}));

  ASSERT_EQ(s.nodes.size(), 1u);
  const Node& node = s.nodes[0];
  EXPECT_EQ(node.name, "root");
  EXPECT_EQ(node.parent, -1);
  EXPECT_EQ(node.world.position, vec3(1, 2, 3));
  EXPECT_EQ(node.world.scale, 2.0f);
  EXPECT_EQ(node.local.rotation, quat(1, 0, 0, 0));
  EXPECT_FALSE(node.mirrored);
  EXPECT_EQ(node.camera, 0);
  EXPECT_EQ(node.light, 0);
  EXPECT_EQ(node.rest.translation, vec3(1, 2, 3));
  EXPECT_EQ(node.pose.scale, vec3(2.0f));  // a node read is at rest
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_EQ(s.instances[0].name, "tri");
  EXPECT_EQ(s.instances[0].node_to_world.position, vec3(1, 2, 3));
  EXPECT_EQ(s.instances[0].node, 0);
  EXPECT_EQ(s.instances[0].skin, -1);
  ASSERT_EQ(s.instances[0].copies.size(), 1u);
  EXPECT_EQ(s.instances[0].copies[0].position, vec3(0, 0, 5));
  ASSERT_EQ(s.points_and_lines.size(), 1u);
  EXPECT_EQ(s.points_and_lines[0].name, "dots");
  EXPECT_EQ(s.points_and_lines[0].kind, PrimitiveKind::points);
  EXPECT_EQ(s.points_and_lines[0].positions[1], vec3(1, 1, 1));
  EXPECT_EQ(s.points_and_lines[0].indices, (std::vector<uint32_t>{0, 1}));

  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].name, "eye");
  EXPECT_EQ(s.cameras[0].camera.camera_to_world.position, vec3(0, 0, 4));
  EXPECT_EQ(s.cameras[0].camera.fov_y, 0.5f);
  EXPECT_EQ(s.cameras[0].camera.near_plane, 0.25f);
  EXPECT_EQ(s.cameras[0].camera.far_plane, 50.0f);
  EXPECT_FALSE(s.cameras[0].camera.orthographic);
  EXPECT_EQ(s.cameras[0].aspect_ratio, 1.5f);
  ASSERT_EQ(s.lights.size(), 1u);
  const PunctualLight& light = s.lights[0];
  EXPECT_EQ(light.name, "lamp");
  EXPECT_EQ(light.type, LightType::spot);
  EXPECT_EQ(light.color, vec3(1.0f, 0.5f, 0.25f));
  EXPECT_EQ(light.intensity, 3.0f);
  EXPECT_EQ(light.range, 10.0f);
  EXPECT_EQ(light.inner_cone, 0.25f);
  EXPECT_EQ(light.outer_cone, 0.5f);
  EXPECT_EQ(light.position, vec3(1, 2, 3));
  EXPECT_EQ(light.direction, vec3(0, 0, -1));
  EXPECT_TRUE(s.skins.empty());
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_EQ(s.animations[0].name, "move");
  EXPECT_EQ(s.animations[0].end, 1.0f);
  ASSERT_EQ(s.animations[0].channels.size(), 1u);
  const AnimationChannel& channel = s.animations[0].channels[0];
  EXPECT_EQ(channel.path, AnimationPath::translation);
  EXPECT_EQ(channel.interpolation, Interpolation::step);
  EXPECT_EQ(channel.times, (std::vector<float>{0.0f, 1.0f}));
  EXPECT_EQ(channel.values[1], vec4(2, 2, 3, 0));
  EXPECT_EQ(s.camera.fov_y, 0.75f);
  EXPECT_EQ(s.ambient, vec3(0.0625f));
  EXPECT_EQ(s.shading, ShadingModel::pbr);
}

TEST(VsrFormat, EveryAssetModelRoundTripsProcessed) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  for (const auto& file : models) {
    const Scene scene = import_gltf(file, test::images_left_encoded());
    const std::vector<uint8_t> bytes = encode_vsr(scene);
    const Scene back = decode_vsr(bytes, file.string());
    expect_same_meshes(as_stored(scene, VertexFormat::compact), back, Reference::octahedral);
    // Nothing drifts: encoding a mesh read back gives the values it was read with.
    Scene again = back;
    for (Mesh& mesh : again.meshes) mesh = decode_compact_vertices(mesh, compact_vertices(mesh));
    expect_same_meshes(back, again);
    expect_same_meshes(back, decode_vsr(encode_vsr(back), "again.vsr"));
    for (const Mesh& mesh : back.meshes)
      EXPECT_EQ(test::triangles_with_negative_corner_pairs(mesh), 0u) << file << " " << mesh.name;
    EXPECT_EQ(back.instances.size(), scene.instances.size()) << file;
    EXPECT_EQ(back.nodes.size(), scene.nodes.size()) << file;
    EXPECT_EQ(back.images.size(), scene.images.size()) << file;
    for (size_t i = 0; i < back.images.size(); ++i)
      EXPECT_EQ(back.images[i].encoded, scene.images[i].encoded);
    // Skins and animations survive: the same pose gives the same bones.
    ASSERT_EQ(back.skins.size(), scene.skins.size()) << file;
    ASSERT_EQ(back.animations.size(), scene.animations.size()) << file;
    if (!scene.animations.empty()) {
      Scene posed = scene, posed_back = back;
      pose_scene(posed, 0, 0.6f);
      pose_scene(posed_back, 0, 0.6f);
      for (size_t k = 0; k < posed.skins.size(); ++k) {
        const auto a = bone_spatials(posed, posed.skins[k]);
        const auto b = bone_spatials(posed_back, posed_back.skins[k]);
        ASSERT_EQ(a.size(), b.size());
        for (size_t j = 0; j < a.size(); ++j) {
          EXPECT_EQ(a[j].position, b[j].position) << file;
          EXPECT_EQ(a[j].rotation, b[j].rotation) << file;
        }
      }
      for (size_t n = 0; n < posed.nodes.size(); ++n)
        EXPECT_EQ(posed.nodes[n].world.position, posed_back.nodes[n].world.position) << file;
    }
  }
}

// What a compact file does with the reference frames and indices: octahedral directions and
// 16-bit indices where they hold the mesh, float and 32-bit where they do not.
TEST(VsrFormat, CompactFilesNarrowReferenceFramesAndIndicesOnlyWhereLossless) {
  Scene scene = make_default_scene();
  const size_t bytes = encode_vsr(scene).size();
  // A reference normal that is not unit length keeps its length: that mesh stays float.
  Mesh& odd = scene.meshes[0];
  ASSERT_FALSE(odd.reference_normals.empty());
  odd.reference_normals[0] *= 2.0f;
  const Scene back = decode_vsr(encode_vsr(scene), "odd.vsr");
  EXPECT_EQ(back.meshes[0].reference_normals, odd.reference_normals);
  EXPECT_EQ(back.meshes[0].reference_tangents, odd.reference_tangents);
  EXPECT_GT(encode_vsr(scene).size(), bytes);
  // Past 65,536 vertices the indices are 32-bit, and come back as they were.
  Scene big = make_default_scene();
  Mesh torus_mesh = torus(1.0f, 0.25f, 512, 128);
  ASSERT_GT(torus_mesh.vertex_count(), 65536u);
  big.meshes[0] = torus_mesh;
  const Scene big_back = decode_vsr(encode_vsr(big), "big.vsr");
  EXPECT_EQ(big_back.meshes[0].indices, torus_mesh.indices);
  EXPECT_GT(*std::max_element(torus_mesh.indices.begin(), torus_mesh.indices.end()), 65535u);
}

TEST(VsrFormat, DamageIsDetectedAndNamed) {
  const std::vector<uint8_t> good = encode_vsr(make_default_scene());
  EXPECT_EQ(decode_error({}), "test.vsr: not a Versor scene file (.vsr)");
  std::vector<uint8_t> bad_magic = good;
  bad_magic[6] = '\n';
  EXPECT_EQ(decode_error(bad_magic), "test.vsr: not a Versor scene file (.vsr)");
  std::vector<uint8_t> other_version = good;
  other_version[8] = uint8_t(kVsrVersion + 1);
  EXPECT_EQ(decode_error(other_version),
            "test.vsr: .vsr version " + std::to_string(kVsrVersion + 1) +
                ", this build reads version " + std::to_string(kVsrVersion) +
                " (convert the source file again)");
  std::vector<uint8_t> truncated(good.begin(), good.end() - 100);
  EXPECT_NE(decode_error(truncated).find("truncated or padded"), std::string::npos);
  // Every flipped bit in the payload is caught by the checksum.
  for (size_t at = 32; at < good.size(); at += good.size() / 97) {
    std::vector<uint8_t> flipped = good;
    flipped[at] ^= 0x10;
    EXPECT_EQ(decode_error(flipped), "test.vsr: checksum mismatch, the file is damaged")
        << "byte " << at;
  }
}

// A payload cut short or altered but with a matching header, as a hostile file would be: the
// reader's own bounds and validity checks must catch every one without crashing.
std::vector<uint8_t> rewrapped(std::vector<uint8_t> file, size_t payload_size) {
  file.resize(32 + payload_size);
  uint64_t hash = 14695981039346656037ull;
  for (size_t i = 32; i < file.size(); ++i) hash = (hash ^ file[i]) * 1099511628211ull;
  std::memcpy(file.data() + 16, &payload_size, 8);
  std::memcpy(file.data() + 24, &hash, 8);
  return file;
}

TEST(VsrFormat, ConsistentButTruncatedPayloadsAreRefusedCleanly) {
  const std::vector<uint8_t> good = encode_vsr(make_default_scene());
  const size_t payload = good.size() - 32;
  for (size_t cut = 0; cut < payload; cut += 1 + payload / 211) {
    const std::string message = decode_error(rewrapped(good, cut));
    EXPECT_EQ(message.rfind("test.vsr: ", 0), 0u) << message;
    EXPECT_NE(message, "accepted") << "cut at " << cut;
  }
  // A count far larger than the file: refused before any allocation.
  std::vector<uint8_t> huge = good;
  const uint64_t lots = uint64_t(1) << 60;
  std::memcpy(huge.data() + 32, &lots, 8);  // the scene name's length
  EXPECT_NE(decode_error(rewrapped(huge, payload)).find("more than the file holds"),
            std::string::npos);
}

TEST(VsrFormat, LoadNamesAMissingFile) {
  EXPECT_EQ(test::error_message([] { load_vsr("/nonexistent/scene.vsr"); }),
            "/nonexistent/scene.vsr: no such file");
}

}  // namespace
}  // namespace versor
