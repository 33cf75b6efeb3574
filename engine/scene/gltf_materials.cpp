#include "gltf_materials.h"

#include <algorithm>
#include <cmath>

#include "gltf_names.h"
#include "versor/error.h"

namespace versor::gltf {

namespace {

Wrap wrap_of(int mode) {
  switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return Wrap::clamp_to_edge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return Wrap::mirrored_repeat;
    default:
      return Wrap::repeat;
  }
}

// A texture reference with its KHR_texture_transform (whose texCoord overrides
// the reference's).
template <class Info>
TextureRef texture_ref(const Info& info) {
  TextureRef ref{info.index, uint32_t(std::max(0, info.texCoord)), {}};
  const auto ext = info.extensions.find("KHR_texture_transform");
  if (info.index < 0 || ext == info.extensions.end() || !ext->second.IsObject()) return ref;
  const tinygltf::Value& t = ext->second;
  const auto pair = [&](const char* key, vec2& out) {
    if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2) return;
    out = vec2(float(t.Get(key).Get(0).GetNumberAsDouble()),
               float(t.Get(key).Get(1).GetNumberAsDouble()));
  };
  pair("offset", ref.transform.offset);
  pair("scale", ref.transform.scale);
  if (t.Has("rotation") && t.Get("rotation").IsNumber())
    ref.transform.rotation = float(t.Get("rotation").GetNumberAsDouble());
  if (t.Has("texCoord") && t.Get("texCoord").IsInt())
    ref.uv_set = uint32_t(std::max(0, t.Get("texCoord").GetNumberAsInt()));
  return ref;
}

// A textureInfo that tinygltf leaves as a generic value (inside a material
// extension).
TextureRef texture_ref(const tinygltf::Value& v) {
  tinygltf::TextureInfo info;
  if (!v.IsObject()) return texture_ref(info);
  if (v.Has("index") && v.Get("index").IsInt()) info.index = v.Get("index").GetNumberAsInt();
  if (v.Has("texCoord") && v.Get("texCoord").IsInt())
    info.texCoord = v.Get("texCoord").GetNumberAsInt();
  if (v.Has("extensions") && v.Get("extensions").IsObject()) {
    const tinygltf::Value& extensions = v.Get("extensions");
    for (const std::string& key : extensions.Keys()) info.extensions[key] = extensions.Get(key);
  }
  return texture_ref(info);
}

// KHR_materials_anisotropy: strength, rotation and the direction texture.
void read_anisotropy(const tinygltf::Material& m, Material& out) {
  const auto ext = m.extensions.find("KHR_materials_anisotropy");
  if (ext == m.extensions.end() || !ext->second.IsObject()) return;
  const tinygltf::Value& a = ext->second;
  if (a.Has("anisotropyStrength") && a.Get("anisotropyStrength").IsNumber())
    out.anisotropy_strength = float(a.Get("anisotropyStrength").GetNumberAsDouble());
  if (a.Has("anisotropyRotation") && a.Get("anisotropyRotation").IsNumber())
    out.anisotropy_rotation = float(a.Get("anisotropyRotation").GetNumberAsDouble());
  if (a.Has("anisotropyTexture")) out.anisotropy_texture = texture_ref(a.Get("anisotropyTexture"));
}

// A number of a material extension's object, or `fallback` where the file gives none.
float number(const tinygltf::Value& object, const char* key, float fallback) {
  return object.Has(key) && object.Get(key).IsNumber() ? float(object.Get(key).GetNumberAsDouble())
                                                       : fallback;
}

vec3 color(const tinygltf::Value& object, const char* key, vec3 fallback) {
  if (!object.Has(key) || !object.Get(key).IsArray() || object.Get(key).ArrayLen() != 3)
    return fallback;
  const tinygltf::Value& c = object.Get(key);
  return vec3(float(c.Get(0).GetNumberAsDouble()), float(c.Get(1).GetNumberAsDouble()),
              float(c.Get(2).GetNumberAsDouble()));
}

// The object of material extension `name`, or null where the material does not use it.
const tinygltf::Value* extension(const tinygltf::Material& m, const char* name) {
  const auto ext = m.extensions.find(name);
  return ext != m.extensions.end() && ext->second.IsObject() ? &ext->second : nullptr;
}

// KHR_materials_ior, KHR_materials_specular, KHR_materials_clearcoat and KHR_materials_sheen,
// with the specifications' defaults where a value is absent.
void read_layers(const tinygltf::Material& m, Material& out) {
  if (const tinygltf::Value* ior = extension(m, "KHR_materials_ior"))
    out.dielectric.ior = number(*ior, "ior", 1.5f);
  if (const tinygltf::Value* s = extension(m, "KHR_materials_specular")) {
    out.dielectric.factor = number(*s, "specularFactor", 1.0f);
    if (s->Has("specularTexture")) out.dielectric.texture = texture_ref(s->Get("specularTexture"));
    out.dielectric.color = color(*s, "specularColorFactor", vec3(1.0f));
    if (s->Has("specularColorTexture"))
      out.dielectric.color_texture = texture_ref(s->Get("specularColorTexture"));
  }
  if (const tinygltf::Value* c = extension(m, "KHR_materials_clearcoat")) {
    out.clearcoat.factor = number(*c, "clearcoatFactor", 0.0f);
    if (c->Has("clearcoatTexture")) out.clearcoat.texture = texture_ref(c->Get("clearcoatTexture"));
    out.clearcoat.roughness = number(*c, "clearcoatRoughnessFactor", 0.0f);
    if (c->Has("clearcoatRoughnessTexture"))
      out.clearcoat.roughness_texture = texture_ref(c->Get("clearcoatRoughnessTexture"));
    if (c->Has("clearcoatNormalTexture")) {
      const tinygltf::Value& normal = c->Get("clearcoatNormalTexture");
      out.clearcoat.normal_texture = texture_ref(normal);
      out.clearcoat.normal_scale = number(normal, "scale", 1.0f);
    }
  }
  if (const tinygltf::Value* sh = extension(m, "KHR_materials_sheen")) {
    out.sheen.color = color(*sh, "sheenColorFactor", vec3(0.0f));
    if (sh->Has("sheenColorTexture"))
      out.sheen.color_texture = texture_ref(sh->Get("sheenColorTexture"));
    out.sheen.roughness = number(*sh, "sheenRoughnessFactor", 0.0f);
    if (sh->Has("sheenRoughnessTexture"))
      out.sheen.roughness_texture = texture_ref(sh->Get("sheenRoughnessTexture"));
  }
}

// KHR_materials_transmission, _volume, _dispersion and _iridescence.
void read_transmission(const tinygltf::Material& m, Material& out) {
  if (const tinygltf::Value* t = extension(m, "KHR_materials_transmission")) {
    out.transmission.factor = number(*t, "transmissionFactor", 0.0f);
    if (t->Has("transmissionTexture"))
      out.transmission.texture = texture_ref(t->Get("transmissionTexture"));
  }
  if (const tinygltf::Value* v = extension(m, "KHR_materials_volume")) {
    out.volume.thickness = number(*v, "thicknessFactor", 0.0f);
    if (v->Has("thicknessTexture")) out.volume.thickness_texture = texture_ref(v->Get("thicknessTexture"));
    out.volume.attenuation_distance = number(*v, "attenuationDistance", 0.0f);  // absent: infinite
    out.volume.attenuation_color = color(*v, "attenuationColor", vec3(1.0f));
  }
  if (const tinygltf::Value* d = extension(m, "KHR_materials_dispersion"))
    out.volume.dispersion = number(*d, "dispersion", 0.0f);
  if (const tinygltf::Value* i = extension(m, "KHR_materials_iridescence")) {
    out.iridescence.factor = number(*i, "iridescenceFactor", 0.0f);
    if (i->Has("iridescenceTexture")) out.iridescence.texture = texture_ref(i->Get("iridescenceTexture"));
    out.iridescence.ior = number(*i, "iridescenceIor", 1.3f);
    out.iridescence.thickness_min = number(*i, "iridescenceThicknessMinimum", 100.0f);
    out.iridescence.thickness_max = number(*i, "iridescenceThicknessMaximum", 400.0f);
    if (i->Has("iridescenceThicknessTexture"))
      out.iridescence.thickness_texture = texture_ref(i->Get("iridescenceThicknessTexture"));
  }
}

// glTF's metallic-roughness material as it is, plus the chapter's Phong terms
// for the same surface (for --shading phong): shininess 2 / roughness^4 - 2
// (the Blinn-Phong exponent with the same highlight width as a GGX lobe of that
// roughness), clamped to [2, 256]; specular strength 0.04 for dielectrics
// rising to 0.5 for metals, scaled down by roughness.
Material material_from_gltf(const tinygltf::Material& m, size_t index) {
  Material out;
  out.name = object_name(m.name, "material", index);
  const auto& pbr = m.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() == 4) {
    out.base_color = vec3(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                          float(pbr.baseColorFactor[2]));
    out.opacity = float(pbr.baseColorFactor[3]);
  }
  out.base_color_texture = texture_ref(pbr.baseColorTexture);
  out.metallic = float(pbr.metallicFactor);
  out.roughness = float(pbr.roughnessFactor);
  out.metallic_roughness_texture = texture_ref(pbr.metallicRoughnessTexture);
  out.normal_texture = texture_ref(m.normalTexture);
  out.normal_scale = float(m.normalTexture.scale);
  out.occlusion_texture = texture_ref(m.occlusionTexture);
  out.occlusion_strength = float(m.occlusionTexture.strength);
  if (m.emissiveFactor.size() == 3) {
    out.emissive =
        vec3(float(m.emissiveFactor[0]), float(m.emissiveFactor[1]), float(m.emissiveFactor[2]));
  }
  if (const auto ext = m.extensions.find("KHR_materials_emissive_strength");
      ext != m.extensions.end() && ext->second.Has("emissiveStrength") &&
      ext->second.Get("emissiveStrength").IsNumber()) {
    out.emissive *= float(ext->second.Get("emissiveStrength").GetNumberAsDouble());
  }
  out.emissive_texture = texture_ref(m.emissiveTexture);
  out.alpha_mode = m.alphaMode == "MASK"    ? AlphaMode::mask
                   : m.alphaMode == "BLEND" ? AlphaMode::blend
                                            : AlphaMode::opaque;
  out.alpha_cutoff = float(m.alphaCutoff);
  read_anisotropy(m, out);
  read_layers(m, out);
  read_transmission(m, out);
  out.unlit = m.extensions.count("KHR_materials_unlit") != 0;
  const float roughness = glm::clamp(out.roughness, 0.05f, 1.0f);
  const float metallic = glm::clamp(out.metallic, 0.0f, 1.0f);
  out.shininess = glm::clamp(2.0f / std::pow(roughness, 4.0f) - 2.0f, 2.0f, 256.0f);
  out.specular =
      glm::mix(0.04f, 0.5f, metallic) * (1.0f - 0.7f * roughness) + 0.1f * (1.0f - roughness);
  out.double_sided = m.doubleSided;
  return out;
}

// The image a texture draws: EXT_texture_webp's where it names one (the fallback `source` is for
// viewers without WebP), else the texture's own source. KHR_texture_basisu's KTX2 image cannot be
// transcoded here: its fallback source is drawn, and a texture without one is refused, naming the
// extension.
int texture_source(const tinygltf::Texture& t, size_t index, const tinygltf::Model& model,
                   const std::string& where_file) {
  const auto source_of = [&](const char* extension) {
    const auto ext = t.extensions.find(extension);
    if (ext == t.extensions.end() || !ext->second.Has("source") || !ext->second.Get("source").IsInt())
      return -1;
    return ext->second.Get("source").GetNumberAsInt();
  };
  if (const int webp = source_of("EXT_texture_webp"); webp >= 0) return webp;
  const bool ktx2_source = t.source >= 0 && size_t(t.source) < model.images.size() &&
                           model.images[size_t(t.source)].mimeType == "image/ktx2";
  if (source_of("KHR_texture_basisu") >= 0 && (t.source < 0 || ktx2_source))
    throw Error(where_file + ": texture " + std::to_string(index) +
                " has only a KHR_texture_basisu (KTX2) image, which Versor cannot transcode (no "
                "Basis Universal transcoder among its packages); give it a PNG, JPEG or WebP "
                "fallback source");
  return t.source;
}

}  // namespace

void import_materials(const tinygltf::Model& model, const ImportOptions& options,
                      const std::string& where_file, Scene& scene) {
  for (size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& image = model.images[i];
    ImageData data;
    data.name = !image.uri.empty() && image.uri.rfind("data:", 0) != 0 ? image.uri
                : !image.name.empty()                                  ? image.name
                                      : "image " + std::to_string(i);
    if (image.image.empty()) {
      throw Error(where_file + ": image " + std::to_string(i) + " ('" + data.name +
                  "') has no data");
    }
    // A KTX2 image stays encoded (width 0) even when the rest are decoded: only a texture's
    // fallback draws in its place.
    if (options.decode_images && image.width > 0) {
      data.width = uint32_t(image.width);
      data.height = uint32_t(image.height);
      data.rgba = image.image;
    } else {
      data.encoded = image.image;
    }
    scene.images.push_back(std::move(data));
  }
  for (const tinygltf::Sampler& s : model.samplers) {
    Sampler out;
    out.mag = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::nearest : Filter::linear;
    out.min = (s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ||
               s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
               s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR)
                  ? Filter::nearest
                  : Filter::linear;
    out.mipmaps = s.minFilter != TINYGLTF_TEXTURE_FILTER_NEAREST &&
                  s.minFilter != TINYGLTF_TEXTURE_FILTER_LINEAR;
    out.mip = (s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
               s.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST)
                  ? Filter::nearest
                  : Filter::linear;
    out.wrap_u = wrap_of(s.wrapS);
    out.wrap_v = wrap_of(s.wrapT);
    scene.samplers.push_back(out);
  }
  for (size_t i = 0; i < model.textures.size(); ++i) {
    const tinygltf::Texture& t = model.textures[i];
    const int source = texture_source(t, i, model, where_file);
    if (source < 0 || size_t(source) >= scene.images.size()) {
      throw Error(where_file + ": texture " + std::to_string(i) + " has no usable image source");
    }
    if (t.sampler >= 0 && size_t(t.sampler) >= scene.samplers.size()) {
      throw Error(where_file + ": texture " + std::to_string(i) + " refers to missing sampler " +
                  std::to_string(t.sampler));
    }
    scene.textures.push_back(Texture{uint32_t(source), t.sampler});
  }
  for (size_t i = 0; i < model.materials.size(); ++i) {
    Material material = material_from_gltf(model.materials[i], i);
    for (const auto& [name, ref] : textures_of(material)) {
      if (ref->texture >= 0 && ref->uv_set > kMaxUvSet) {
        throw Error(where_file + ": material " + std::to_string(i) + "'s " + name +
                    " texture samples " + uv_set_name(ref->uv_set) +
                    "; Versor reads TEXCOORD_0 to " + uv_set_name(kMaxUvSet));
      }
    }
    scene.materials.push_back(std::move(material));
  }
  // KHR_materials_variants: the variants' names (the primitives map them to materials).
  if (const auto ext = model.extensions.find("KHR_materials_variants");
      ext != model.extensions.end() && ext->second.Has("variants")) {
    const tinygltf::Value& variants = ext->second.Get("variants");
    for (size_t i = 0; variants.IsArray() && i < variants.ArrayLen(); ++i) {
      const tinygltf::Value& v = variants.Get(int(i));
      scene.variants.push_back(v.Has("name") && v.Get("name").IsString()
                                   ? v.Get("name").Get<std::string>()
                                   : "variant " + std::to_string(i));
    }
  }
}

uint32_t default_material(Scene& scene) {
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    if (scene.materials[i].name == "default (glTF)") return uint32_t(i);
  }
  Material m;
  m.name = "default (glTF)";
  m.base_color = vec3(1.0f);
  m.metallic = 1.0f;  // glTF: the default material is metallicFactor 1, roughnessFactor 1
  m.roughness = 1.0f;
  m.specular = 0.1f;
  m.shininess = 8.0f;
  scene.materials.push_back(m);
  return uint32_t(scene.materials.size() - 1);
}

}  // namespace versor::gltf
