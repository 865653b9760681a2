#include "camanim/scene/gltf_materials.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/image/image_decode.hpp"

namespace camanim::gltf {
namespace {

WrapMode wrap_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return WrapMode::clamp_to_edge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return WrapMode::mirrored_repeat;
    default: return WrapMode::repeat;
  }
}

// Nearest when texels within a mip level are not interpolated
// (NEAREST, NEAREST_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR); undefined = linear.
FilterMode filter_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: return FilterMode::nearest;
    default: return FilterMode::linear;
  }
}

// Which mip levels minFilter asks for; undefined = trilinear (the spec leaves it open).
MipmapMode mipmap_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR: return MipmapMode::none;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: return MipmapMode::nearest;
    default: return MipmapMode::linear;
  }
}

// Resolves texture infos to TextureRefs, decoding each image on its first use.
class TextureResolver {
 public:
  explicit TextureResolver(LoadContext& context) : context_(context), model_(context.model) {}

  TextureRef texture_ref(const tinygltf::TextureInfo& info, int tex_coord, const std::string& item);

 private:
  int image_slot(int image_index);

  LoadContext& context_;
  const tinygltf::Model& model_;
  std::map<int, int> image_slots_;  // glTF image -> Scene::images index, -1 = dropped
};

int TextureResolver::image_slot(int image_index) {
  auto found = image_slots_.find(image_index);
  if (found != image_slots_.end()) return found->second;
  const tinygltf::Image& image = model_.images[std::size_t(image_index)];
  const std::string item = indexed("images", std::size_t(image_index));
  const std::string name = !image.uri.empty() && image.uri.rfind("data:", 0) != 0
                               ? image.uri
                               : (!image.name.empty() ? image.name : item);
  int slot = -1;
  try {
    if (!image.as_is || image.image.empty()) {
      throw InputError(image.uri.empty() ? std::string("image data is missing")
                                         : "image file \"" + image.uri + "\" is missing or unreadable");
    }
    TextureImage decoded = decode_texture(image.image, name);
    slot = int(context_.scene.images.size());
    context_.scene.images.push_back(std::move(decoded));
  } catch (const InputError& e) {
    // decode_texture's message starts with `name`, which may already be the item
    const std::string where = name == item ? std::string() : item;
    if (!context_.options.lenient) context_.fail(where, e.what());
    context_.warn(where, std::string(e.what()) + "; texture dropped");
  }
  image_slots_[image_index] = slot;
  return slot;
}

TextureRef TextureResolver::texture_ref(const tinygltf::TextureInfo& info, int tex_coord, const std::string& item) {
  TextureRef ref;
  if (info.index == -1) return ref;
  if (!in_range(info.index, model_.textures.size())) {
    context_.fail(item + ".index", "texture " + std::to_string(info.index) + " does not exist");
  }
  const tinygltf::Texture& texture = model_.textures[std::size_t(info.index)];
  const std::string texture_item = indexed("textures", std::size_t(info.index));
  int source = texture.source;
  if (source == -1) {
    // Image formats by extension (EXT_texture_webp, ...): OIIO may still read them.
    for (const auto& [name, value] : texture.extensions) {
      if (std::optional<int> s = integer(member(value, "source"))) source = *s;
    }
  }
  if (source == -1) {
    context_.warn(texture_item, "has no image source; texture dropped");
    return ref;
  }
  if (!in_range(source, model_.images.size())) {
    context_.fail(texture_item + ".source", "image " + std::to_string(source) + " does not exist");
  }
  if (texture.sampler != -1) {
    if (!in_range(texture.sampler, model_.samplers.size())) {
      context_.fail(texture_item + ".sampler", "sampler " + std::to_string(texture.sampler) + " does not exist");
    }
    const tinygltf::Sampler& sampler = model_.samplers[std::size_t(texture.sampler)];
    ref.wrap_s = wrap_mode(sampler.wrapS);
    ref.wrap_t = wrap_mode(sampler.wrapT);
    ref.mag_filter = filter_mode(sampler.magFilter);
    ref.min_filter = filter_mode(sampler.minFilter);
    ref.mipmap = mipmap_mode(sampler.minFilter);
  }
  ref.texcoord = tex_coord;
  if (const tinygltf::Value* transform = extension(info.extensions, "KHR_texture_transform")) {
    UvTransform uv;
    if (std::optional<glm::vec2> offset = vec2(member(*transform, "offset"))) uv.offset = *offset;
    if (std::optional<double> rotation = number(member(*transform, "rotation"))) uv.rotation = float(*rotation);
    if (std::optional<glm::vec2> scale = vec2(member(*transform, "scale"))) uv.scale = *scale;
    if (std::optional<int> override_set = integer(member(*transform, "texCoord"))) ref.texcoord = *override_set;
    ref.transform = uv;
  }
  if (ref.texcoord != 0 && ref.texcoord != 1) {
    context_.warn(item, "TEXCOORD_" + std::to_string(ref.texcoord) +
                            " is not supported (only 0 and 1); texture dropped");
    return TextureRef{};
  }
  ref.image = image_slot(source);
  if (ref.image < 0) return TextureRef{};
  return ref;
}

// A textureInfo inside an extension's JSON, which tinygltf leaves unparsed.
tinygltf::TextureInfo texture_info(const LoadContext& context, const tinygltf::Value* value, const std::string& item) {
  tinygltf::TextureInfo info;
  if (value == nullptr) return info;
  if (!value->IsObject()) context.fail(item, "is not a textureInfo object");
  const std::optional<int> index = integer(member(*value, "index"));
  if (!index) context.fail(item + ".index", "is missing or not an integer");
  info.index = *index;
  if (member(*value, "texCoord") != nullptr) {
    const std::optional<int> set = integer(member(*value, "texCoord"));
    if (!set) context.fail(item + ".texCoord", "is not an integer");
    info.texCoord = *set;
  }
  if (const tinygltf::Value* extensions = member(*value, "extensions"); extensions != nullptr && extensions->IsObject()) {
    for (const std::string& key : extensions->Keys()) info.extensions[key] = extensions->Get(key);
  }
  return info;
}

// A factor of KHR_materials_clearcoat: absent = 0 (both default to 0), outside [0, 1] clamped with a warning.
float unit_factor(LoadContext& context, const tinygltf::Value& object, const char* key, const std::string& item) {
  const tinygltf::Value* value = member(object, key);
  if (value == nullptr) return 0.0f;
  const std::optional<double> factor = number(value);
  if (!factor) context.fail(item + "." + key, "is not a finite number");
  if (*factor < 0.0 || *factor > 1.0) {
    context.warn(item + "." + key, format_double(*factor) + " is outside [0, 1]; clamped");
  }
  return std::clamp(float(*factor), 0.0f, 1.0f);
}

// KHR_materials_clearcoat: the coat's strength (R), roughness (G) and normal map.
void convert_clearcoat(LoadContext& context, TextureResolver& textures, const tinygltf::Material& source,
                       const std::string& material_item, Material& out) {
  const tinygltf::Value* coat = extension(source.extensions, "KHR_materials_clearcoat");
  if (coat == nullptr) return;
  const std::string item = material_item + ".extensions.KHR_materials_clearcoat";
  if (!coat->IsObject()) context.fail(item, "is not an object");
  out.clearcoat_factor = unit_factor(context, *coat, "clearcoatFactor", item);
  out.clearcoat_roughness_factor = unit_factor(context, *coat, "clearcoatRoughnessFactor", item);
  const auto coat_texture = [&](const char* key) {
    const std::string texture_item = item + "." + key;
    const tinygltf::TextureInfo info = texture_info(context, member(*coat, key), texture_item);
    return textures.texture_ref(info, info.texCoord, texture_item);
  };
  out.clearcoat_texture = coat_texture("clearcoatTexture");
  out.clearcoat_roughness_texture = coat_texture("clearcoatRoughnessTexture");
  out.clearcoat_normal_texture = coat_texture("clearcoatNormalTexture");
  if (const tinygltf::Value* normal = member(*coat, "clearcoatNormalTexture"); normal != nullptr) {
    const std::optional<double> scale = number(member(*normal, "scale"));
    out.clearcoat_normal_texture.scale = scale ? float(*scale) : 1.0f;
  }
}

}  // namespace

void convert_materials(LoadContext& context) {
  TextureResolver textures(context);
  context.scene.materials.reserve(context.model.materials.size());
  for (std::size_t m = 0; m < context.model.materials.size(); ++m) {
    const tinygltf::Material& source = context.model.materials[m];
    const std::string item = indexed("materials", m);
    Material out;
    out.name = source.name;
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      for (int k = 0; k < 4; ++k) out.base_color_factor[k] = float(pbr.baseColorFactor[std::size_t(k)]);
    }
    out.metallic_factor = float(pbr.metallicFactor);
    out.roughness_factor = float(pbr.roughnessFactor);
    if (source.emissiveFactor.size() == 3) {
      for (int k = 0; k < 3; ++k) out.emissive_factor[k] = float(source.emissiveFactor[std::size_t(k)]);
    }
    if (const tinygltf::Value* strength = extension(source.extensions, "KHR_materials_emissive_strength")) {
      if (std::optional<double> s = number(member(*strength, "emissiveStrength"))) out.emissive_strength = float(*s);
    }
    if (!all_finite(out.base_color_factor) || !all_finite(out.emissive_factor) ||
        !std::isfinite(out.metallic_factor) || !std::isfinite(out.roughness_factor) ||
        !std::isfinite(out.emissive_strength) || out.emissive_strength < 0.0f) {
      context.fail(item, "a factor is not finite or out of range");
    }
    out.base_color_factor = glm::clamp(out.base_color_factor, 0.0f, 1.0f);
    out.metallic_factor = std::clamp(out.metallic_factor, 0.0f, 1.0f);
    out.roughness_factor = std::clamp(out.roughness_factor, 0.0f, 1.0f);
    out.emissive_factor = glm::clamp(out.emissive_factor, 0.0f, 1.0f);
    if (source.alphaMode == "MASK") {
      out.alpha_mode = AlphaMode::mask;
    } else if (source.alphaMode == "BLEND") {
      out.alpha_mode = AlphaMode::blend;
    } else if (source.alphaMode != "OPAQUE") {
      context.warn(item + ".alphaMode", "unknown mode \"" + source.alphaMode + "\"; using OPAQUE");
    }
    out.alpha_cutoff = std::isfinite(source.alphaCutoff) ? float(source.alphaCutoff) : 0.5f;
    out.double_sided = source.doubleSided;

    out.base_color_texture = textures.texture_ref(pbr.baseColorTexture, pbr.baseColorTexture.texCoord,
                                                  item + ".pbrMetallicRoughness.baseColorTexture");
    out.metallic_roughness_texture =
        textures.texture_ref(pbr.metallicRoughnessTexture, pbr.metallicRoughnessTexture.texCoord,
                             item + ".pbrMetallicRoughness.metallicRoughnessTexture");
    out.emissive_texture = textures.texture_ref(source.emissiveTexture, source.emissiveTexture.texCoord,
                                                item + ".emissiveTexture");
    // Normal and occlusion infos are separate tinygltf types; share the code.
    auto as_info = [](int index, int tex_coord, const tinygltf::ExtensionMap& extensions) {
      tinygltf::TextureInfo info;
      info.index = index;
      info.texCoord = tex_coord;
      info.extensions = extensions;
      return info;
    };
    const auto& normal = source.normalTexture;
    out.normal_texture = textures.texture_ref(as_info(normal.index, normal.texCoord, normal.extensions),
                                              normal.texCoord, item + ".normalTexture");
    out.normal_texture.scale = std::isfinite(normal.scale) ? float(normal.scale) : 1.0f;
    const auto& occlusion = source.occlusionTexture;
    out.occlusion_texture = textures.texture_ref(as_info(occlusion.index, occlusion.texCoord, occlusion.extensions),
                                                 occlusion.texCoord, item + ".occlusionTexture");
    out.occlusion_texture.scale =
        std::isfinite(occlusion.strength) ? std::clamp(float(occlusion.strength), 0.0f, 1.0f) : 1.0f;
    convert_clearcoat(context, textures, source, item, out);
    context.scene.materials.push_back(std::move(out));
  }
}

}  // namespace camanim::gltf
