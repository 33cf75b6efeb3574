#include "viewer_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "versor/math/tone_mapping.h"

namespace {

void model_section(const ModelFacts& f) {
  if (!ImGui::CollapsingHeader("Model", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextUnformatted(std::filesystem::path(f.source).filename().string().c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.source.c_str());
  ImGui::Text("%zu vertices, %zu triangles", f.vertices, f.triangles);
  ImGui::Text("%.1f bytes per vertex (%s)", f.bytes_per_vertex, f.vertex_format.c_str());
  if (f.hemisphere_known)
    ImGui::Text("hemispheres: %zu clones, %zu splits, %zu odd triangles", f.cloned_vertices,
                f.edge_splits, f.odd_triangles);
  ImGui::TextDisabled("%s", f.device.c_str());
}

void rendering_section(PanelState& s) {
  if (!ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int path = *s.path == versor::render::LightingPath::forward ? 0 : 1;
  ImGui::TextUnformatted("pipeline");
  ImGui::SameLine();
  ImGui::RadioButton("forward", &path, 0);
  ImGui::SameLine();
  if (!s.deferred_available) ImGui::BeginDisabled();
  ImGui::RadioButton("deferred", &path, 1);
  if (!s.deferred_available) ImGui::EndDisabled();
  *s.path =
      path == 0 ? versor::render::LightingPath::forward : versor::render::LightingPath::deferred;
  int tangents = *s.tangents == versor::render::TangentPath::quat ? 0 : 1;
  ImGui::TextUnformatted("tangents");
  ImGui::SameLine();
  ImGui::RadioButton("quaternion", &tangents, 0);
  ImGui::SameLine();
  ImGui::RadioButton("TBN reference", &tangents, 1);
  *s.tangents =
      tangents == 0 ? versor::render::TangentPath::quat : versor::render::TangentPath::tbn;
  int shading = s.scene->shading == versor::ShadingModel::pbr ? 0 : 1;
  ImGui::TextUnformatted("shading");
  ImGui::SameLine();
  ImGui::RadioButton("metallic-roughness", &shading, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Phong", &shading, 1);
  s.scene->shading = shading == 0 ? versor::ShadingModel::pbr : versor::ShadingModel::phong;
  int curve = int(s.view->tone_mapping);
  ImGui::TextUnformatted("tone mapping");
  for (versor::ToneMapping c : versor::kToneMappings) {
    ImGui::SameLine();
    ImGui::RadioButton(versor::to_string(c), &curve, int(c));
  }
  s.view->tone_mapping = versor::ToneMapping(curve);
  ImGui::SliderFloat("exposure (EV)", &s.view->exposure_ev, -6.0f, 6.0f, "%+.1f");
  ImGui::Checkbox("shadows", &s.view->shadows);
  ImGui::Text("environment: %s", std::filesystem::path(s.environment).filename().string().c_str());
  if (!s.effects.empty()) ImGui::TextWrapped("%s", s.effects.c_str());
  ImGui::Checkbox("environment light", &s.view->environment_light);
  ImGui::SameLine();
  ImGui::Checkbox("environment background", &s.view->environment_background);
  ImGui::Checkbox("culling", &s.view->culling);
  ImGui::SameLine();
  if (!s.view->culling) ImGui::BeginDisabled();
  ImGui::Checkbox("occlusion", &s.view->occlusion);
  ImGui::SliderFloat("LOD error (px)", &s.view->lod_error_pixels, 0.0f, 8.0f, "%.2f");
  if (!s.view->culling) ImGui::EndDisabled();
}

// KHR_materials_variants: the file's variants, the one drawn marked; picking one switches to it.
void variants_section(PanelState& s) {
  const std::vector<std::string>& variants = s.scene->variants;
  if (variants.empty() || !ImGui::CollapsingHeader("Material variants", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  int picked = s.variant;
  ImGui::RadioButton("the file's own materials", &picked, -1);
  for (size_t i = 0; i < variants.size(); ++i) {
    const std::string label = variants[i] + "##variant" + std::to_string(i);
    ImGui::RadioButton(label.c_str(), &picked, int(i));
  }
  if (picked != s.variant) {
    s.variant = picked;
    s.select_variant = true;
  }
}

void camera_section(PanelState& s) {
  if (!ImGui::CollapsingHeader("Camera")) return;
  if (ImGui::Button("reset the orbit camera")) s.reset_camera = true;
  for (size_t i = 0; i < s.scene->cameras.size(); ++i) {
    const std::string label =
        "look through '" + s.scene->cameras[i].name + "'##" + std::to_string(i);
    if (ImGui::Button(label.c_str())) s.view_camera = int(i);
  }
  versor::Camera& c = s.scene->camera;
  if (!c.orthographic) ImGui::SliderFloat("field of view", &c.fov_y, 0.1f, 2.5f, "%.2f rad");
}

void lights_section(PanelState& s) {
  if (!ImGui::CollapsingHeader("Lights")) return;
  std::vector<versor::PunctualLight>& lights = s.scene->lights;
  if (lights.empty()) ImGui::TextDisabled("the default rig (the scene has no lights)");
  for (size_t i = 0; i < lights.size(); ++i) {
    versor::PunctualLight& l = lights[i];
    ImGui::PushID(int(i));
    const std::string title = l.name.empty() ? "light " + std::to_string(i) : l.name;
    if (ImGui::TreeNode("light", "%s (%s)", title.c_str(), versor::light_type_name(l.type))) {
      ImGui::ColorEdit3("colour", &l.color.x);
      ImGui::DragFloat("intensity", &l.intensity, 0.05f * std::max(l.intensity, 0.1f), 0.0f, 1e6f);
      if (l.type != versor::LightType::directional)
        ImGui::DragFloat("range (0: infinite)", &l.range, 0.05f, 0.0f, 1e6f);
      if (l.type == versor::LightType::spot) {
        ImGui::SliderFloat("inner cone", &l.inner_cone, 0.0f, l.outer_cone, "%.2f rad");
        ImGui::SliderFloat("outer cone", &l.outer_cone, l.inner_cone, 1.5707f, "%.2f rad");
      }
      ImGui::Checkbox("casts shadows", &l.casts_shadows);
      if (ImGui::Button("remove")) {
        lights.erase(lights.begin() + std::ptrdiff_t(i));
        ImGui::TreePop();
        ImGui::PopID();
        break;
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (ImGui::Button("add a point light at the camera")) {
    versor::PunctualLight l;
    l.name = "added " + std::to_string(lights.size());
    l.position = s.scene->camera.camera_to_world.position;
    l.intensity = 5.0f;
    lights.push_back(l);
  }
}

void animation_section(PanelState& s) {
  if (!ImGui::CollapsingHeader("Animation")) return;
  const std::vector<versor::Animation>& animations = s.scene->animations;
  if (animations.empty()) {
    ImGui::TextDisabled("no animations");
  } else {
    const int current = *s.animation;
    const char* name = current >= 0 ? animations[size_t(current)].name.c_str() : "(rest pose)";
    if (ImGui::BeginCombo("animation", name)) {
      for (size_t i = 0; i < animations.size(); ++i)
        if (ImGui::Selectable(animations[i].name.c_str(), int(i) == current)) {
          *s.animation = int(i);
          *s.animation_time = 0.0;
        }
      ImGui::EndCombo();
    }
    if (*s.animation >= 0) {
      ImGui::Checkbox("paused", s.paused);
      const float duration = animations[size_t(*s.animation)].duration();
      float t = duration > 0.0f ? float(std::fmod(*s.animation_time, double(duration))) : 0.0f;
      if (ImGui::SliderFloat("time", &t, 0.0f, duration, "%.2f s")) {
        *s.animation_time = t;
        *s.paused = true;
      }
    }
  }
  for (const versor::Skin& skin : s.scene->skins)
    ImGui::BulletText("skin '%s': %zu joints", skin.name.c_str(), skin.joints.size());
}

void files_section(PanelState& s) {
  if (!s.loading.empty()) {
    ImGui::Text("loading %s", std::filesystem::path(s.loading).filename().string().c_str());
    ImGui::ProgressBar(s.loading_progress, ImVec2(-1, 0));
  }
  if (s.open_error && !s.open_error->empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", s.open_error->c_str());
    ImGui::PopStyleColor();
  }
  if (!ImGui::CollapsingHeader("Files")) return;
  ImGui::TextDisabled("drop a .gltf, .glb, .vsr or .hdr file on the window to open it");
  if (!s.recent) return;
  for (const std::string& file : *s.recent) {
    if (ImGui::Selectable(std::filesystem::path(file).filename().string().c_str())) s.open = file;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", file.c_str());
  }
}

void timings_section(const PanelState& s) {
  if (!ImGui::CollapsingHeader("Timings", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (s.history && !s.history->empty()) {
    float most = 1.0f;
    for (const float ms : *s.history) most = std::max(most, ms);
    char label[64];
    std::snprintf(label, sizeof label, "%.1f ms", s.frame_ms);
    ImGui::PlotLines("frame", s.history->data(), int(s.history->size()), 0, label, 0.0f,
                     most * 1.1f, ImVec2(0, 60));
  }
  ImGui::Text("CPU recording: %.3f ms", s.record_ms);
  if (!s.passes || s.passes->empty()) {
    ImGui::TextDisabled("no GPU timestamps on this queue");
    return;
  }
  double total = 0.0;
  if (ImGui::BeginTable("passes", 2, ImGuiTableFlags_SizingStretchProp)) {
    for (const versor::gpu::TimedSpan& span : *s.passes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(span.name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%8.2f ms", span.ms);
      total += span.ms;
    }
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted("GPU, all passes");
    ImGui::TableNextColumn();
    ImGui::Text("%8.2f ms", total);
    ImGui::EndTable();
  }
}

}  // namespace

void draw_panel(PanelState& s) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Versor (F1 hides)");
  ImGui::Text("%.1f ms a frame (%.1f fps)", s.frame_ms, s.frame_ms > 0 ? 1000.0 / s.frame_ms : 0.0);
  if (ImGui::Button("screenshot (F12)")) s.screenshot = true;
  files_section(s);
  timings_section(s);
  if (s.facts) model_section(*s.facts);
  rendering_section(s);
  variants_section(s);
  camera_section(s);
  lights_section(s);
  animation_section(s);
  ImGui::End();
}
