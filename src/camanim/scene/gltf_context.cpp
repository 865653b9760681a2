#include "camanim/scene/gltf_context.hpp"

#include "camanim/base/errors.hpp"

namespace camanim::gltf {

void LoadContext::fail(const std::string& item, const std::string& problem) const {
  throw InputError(located_message(file, item, problem));
}

void LoadContext::warn(const std::string& item, const std::string& problem) {
  scene.warnings.push_back(located_message(file, item, problem));
}

std::string indexed(const char* array, std::size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

const tinygltf::Value* member(const tinygltf::Value& object, const std::string& key) {
  if (!object.IsObject() || !object.Has(key)) return nullptr;
  return &object.Get(key);
}

const tinygltf::Value* extension(const tinygltf::ExtensionMap& extensions, const std::string& name) {
  auto it = extensions.find(name);
  return it == extensions.end() ? nullptr : &it->second;
}

std::optional<double> number(const tinygltf::Value* value) {
  if (value == nullptr || !value->IsNumber()) return std::nullopt;
  const double x = value->GetNumberAsDouble();
  if (!std::isfinite(x)) return std::nullopt;
  return x;
}

std::optional<int> integer(const tinygltf::Value* value) {
  if (value == nullptr) return std::nullopt;
  if (value->IsInt()) return value->GetNumberAsInt();
  std::optional<double> x = number(value);
  if (!x || *x != std::floor(*x) || *x < -2147483648.0 || *x > 2147483647.0) return std::nullopt;
  return static_cast<int>(*x);
}

std::optional<glm::vec2> vec2(const tinygltf::Value* value) {
  if (value == nullptr || !value->IsArray() || value->ArrayLen() != 2) return std::nullopt;
  std::optional<double> x = number(&value->Get(0)), y = number(&value->Get(1));
  if (!x || !y) return std::nullopt;
  return glm::vec2(float(*x), float(*y));
}

}  // namespace camanim::gltf
