#include "versor/render/resources/scene_geometry.h"

#include <cmath>
#include <utility>

#include "versor/error.h"
#include "versor/gpu/context.h"

namespace versor::render {

namespace {

// A pass's per-frame vec4 per vertex, read back by tests and tools.
gpu::Buffer vertex_output(gpu::Context& context, uint32_t vertex_count, const std::string& name) {
  return gpu::Buffer(context, VkDeviceSize(vertex_count) * sizeof(vec4),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     gpu::MemoryUsage::device_local, name);
}

}  // namespace

SceneGeometry::SceneGeometry(gpu::Context& context, const Scene& scene, VertexFormat format,
                             bool reference_streams)
    : name(scene.name) {
  const bool compact = format == VertexFormat::compact;
  const MeshStreams streams{compact, !compact || reference_streams, reference_streams};
  for (const Mesh& mesh : scene.meshes) {
    meshes.push_back(upload_mesh(context, mesh, streams));
    mesh_bounds.push_back(pose_bounds_basis(mesh));
    const Bounds& b = mesh_bounds.back().rest;
    mesh_centres.push_back(0.5f * (b.min + b.max));
  }

  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& instance = scene.instances[i];
    GpuDraw draw{instance.mesh, shader::GpuDrawConstants{node_slots, instance.material, 0, 0},
                 scene.materials[instance.material].double_sided};
    draw.instance_count = uint32_t(instance.copy_count());
    if (format == VertexFormat::float32)
      draw.constants.float_streams = VERSOR_FLOAT_FRAMES | VERSOR_FLOAT_ATTRIBUTES;
    // The skinning and morph passes write float positions and frames.
    if (instance.skin >= 0 || scene.meshes[instance.mesh].morphed())
      draw.constants.float_streams |= VERSOR_FLOAT_FRAMES;
    node_slots += draw.instance_count;
    if (scene.meshes[instance.mesh].morphed()) {
      const uint32_t n = meshes[instance.mesh].vertex_count;
      const auto out = [&](const char* what) {
        return vertex_output(context, n, scene.name + " " + instance.name + " morphed " + what);
      };
      draw.morphed = int32_t(morphed.size());
      GpuMorphedInstance& m =
          morphed.emplace_back(GpuMorphedInstance{instance.mesh, out("positions"), out("frames")});
      // The morphed reference streams wait, like the mesh's own, for the reference pipeline.
      if (meshes[instance.mesh].streams.reference) {
        m.normals = out("normals");
        m.tangents = out("tangents");
      }
    }
    // Transmissive surfaces read the opaque scene's picture (KHR_materials_transmission), so they
    // are drawn after it, with the blended ones.
    const Material& material = scene.materials[instance.material];
    draw.after_opaque = material.alpha_mode == AlphaMode::blend || material.transmission.factor > 0.0f;
    draw.masked = scene.materials[instance.material].alpha_mode == AlphaMode::mask;
    if (instance.skin >= 0) {
      // Skinned vertices are in world space: the draw's node spatial is the identity.
      const uint32_t n = meshes[instance.mesh].vertex_count;
      const auto out = [&](const char* what) {
        return vertex_output(context, n, scene.name + " " + instance.name + " skinned " + what);
      };
      draw.skinned = int32_t(skinned.size());
      skinned.push_back(GpuSkinnedInstance{instance.mesh, uint32_t(instance.skin), out("positions"),
                                           out("frames"), out("lbs positions"), out("lbs normals"),
                                           out("lbs tangents"), draw.morphed});
    }
    draws.push_back(draw);
  }
  for (const PointsOrLines& p : scene.points_and_lines) {
    std::vector<vec4> positions, colors;
    for (size_t v = 0; v < p.positions.size(); ++v) {
      positions.push_back(vec4(p.positions[v], 1.0f));
      colors.push_back(p.colors.empty() ? vec4(1.0f) : p.colors[v]);
    }
    GpuPointsOrLines g{
        p.kind,
        gpu::create_buffer_with_data(context, std::span<const vec4>(positions), storage,
                                     scene.name + " " + p.name + " positions"),
        gpu::create_buffer_with_data(context, std::span<const vec4>(colors), storage,
                                     scene.name + " " + p.name + " colours"),
        gpu::create_buffer_with_data(context, std::span<const uint32_t>(p.indices),
                                     VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                     scene.name + " " + p.name + " indices"),
        uint32_t(p.indices.size()),
        uint32_t(p.copy_count()),
        shader::GpuPointsConstants{node_slots, p.material,
                                   context.large_points() ? kPointSize : 1.0f, 0}};
    node_slots += g.instance_count;
    points_and_lines.push_back(std::move(g));
  }
  for (const Skin& skin : scene.skins) skin_joint_counts.push_back(uint32_t(skin.joints.size()));
}

std::vector<GpuMesh> SceneGeometry::add_reference_streams(gpu::Context& context,
                                                          const Scene& scene) {
  const MeshStreams reference{false, true, true};
  // Upload into copies so that a failure leaves the meshes as they were.
  std::vector<std::pair<size_t, GpuMesh>> added;
  for (size_t i = 0; i < meshes.size(); ++i) {
    if (meshes[i].streams.covers(reference)) continue;
    GpuMesh& mesh = added.emplace_back(i, GpuMesh{}).second;
    mesh.streams = meshes[i].streams;
    add_streams(context, mesh, scene.meshes[i], reference);
  }
  // Swapped in: `replaced` ends up holding the buffers frames in flight may still read.
  std::vector<GpuMesh> replaced;
  for (auto& [i, streams] : added) {
    GpuMesh& mesh = meshes[i];
    // Each stream the copy uploaded that the mesh lacks (a mesh with COLOR_0 keeps its own).
    for (size_t k = 0; k < kVertexStreamCount; ++k) {
      gpu::Buffer& own = mesh.stream_buffers[k];
      if (own.handle() == VK_NULL_HANDLE) std::swap(own, streams.stream_buffers[k]);
    }
    if (streams.joints.handle() != VK_NULL_HANDLE) {
      std::swap(mesh.joints, streams.joints);
      std::swap(mesh.weights, streams.weights);
    }
    mesh.streams.float_vertices = mesh.streams.reference = true;
    replaced.push_back(std::move(streams));
  }
  for (GpuMorphedInstance& m : morphed) {
    if (m.normals.handle() != VK_NULL_HANDLE) continue;
    const uint32_t n = meshes[m.mesh].vertex_count;
    m.normals = vertex_output(context, n, name + " morphed normals");
    m.tangents = vertex_output(context, n, name + " morphed tangents");
  }
  return replaced;
}

VkDeviceSize SceneGeometry::vertex_bytes() const {
  VkDeviceSize bytes = 0;
  for (const GpuMesh& mesh : meshes) bytes += mesh.vertex_bytes();
  return bytes;
}

VkDeviceSize SceneGeometry::index_bytes() const {
  VkDeviceSize bytes = 0;
  for (const GpuMesh& mesh : meshes) bytes += mesh.index_bytes();
  return bytes;
}

void SceneGeometry::check_shape(const Scene& scene) const {
  const std::string where = "scene '" + scene.name + "' ";
  const auto changed = [&](const std::string& what) {
    throw Error(where + "changed since it was uploaded (" + what +
                "): after adding or removing meshes, materials, instances or skins, upload it " +
                "again (Renderer::scene_changed)");
  };
  if (scene.instances.size() != draws.size())
    changed(std::to_string(scene.instances.size()) + " instances, " + std::to_string(draws.size()) +
            " uploaded");
  if (scene.points_and_lines.size() != points_and_lines.size())
    changed(std::to_string(scene.points_and_lines.size()) + " points and lines, " +
            std::to_string(points_and_lines.size()) + " uploaded");
  for (size_t i = 0; i < points_and_lines.size(); ++i) {
    if (scene.points_and_lines[i].copy_count() != points_and_lines[i].instance_count)
      changed("points or lines " + std::to_string(i) + " has another number of copies");
  }
  if (scene.skins.size() != skin_joint_counts.size())
    changed(std::to_string(scene.skins.size()) + " skins, " +
            std::to_string(skin_joint_counts.size()) + " uploaded");
  for (size_t i = 0; i < draws.size(); ++i) {
    const Instance& instance = scene.instances[i];
    const int32_t skinned_index = draws[i].skinned;
    const int32_t skin = skinned_index >= 0 ? int32_t(skinned[size_t(skinned_index)].skin) : -1;
    if (instance.mesh != draws[i].mesh || instance.material != draws[i].constants.material_index ||
        instance.skin != skin || instance.copy_count() != draws[i].instance_count)
      changed("instance " + std::to_string(i) +
              " has another mesh, material, skin or number of copies");
    const Spatial& s = instance.node_to_world;
    if (!(s.scale > 0.0f) || !std::isfinite(s.scale))
      throw Error(where + "instance '" + instance.name + "': scale " + std::to_string(s.scale) +
                  " is not positive and finite");
  }
  for (size_t k = 0; k < skin_joint_counts.size(); ++k) {
    const Skin& skin = scene.skins[k];
    if (skin.joints.size() != skin_joint_counts[k] ||
        skin.inverse_bind.size() != skin.joints.size())
      changed("skin " + std::to_string(k) + " has another number of joints");
    for (int32_t joint : skin.joints) {
      if (joint < 0 || size_t(joint) >= scene.nodes.size())
        changed("skin " + std::to_string(k) + " names node " + std::to_string(joint) +
                ", which does not exist");
    }
  }
}

}  // namespace versor::render
