// glTF 2.0 animation samplers (section 3.11 and appendix C of the spec), shared
// by camera import (interchange/gltf_camera) and scene node animation (scene/):
//   STEP         the value of the last key at or before t;
//   LINEAR       lerp; for rotations slerp along the short arc;
//   CUBICSPLINE  Hermite: v(t) = (2s^3 - 3s^2 + 1) v_k + (s^3 - 2s^2 + s) h b_k
//                        + (-2s^3 + 3s^2) v_k+1 + (s^3 - s^2) h a_k+1,
//                s = (t - t_k) / h, h = t_k+1 - t_k, b_k the out-tangent of key k,
//                a_k+1 the in-tangent of key k+1; rotations are normalised by the caller.
// Before the first key a sampler holds its first value, after the last its last.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace camanim {

enum class GltfInterpolation { step, linear, cubic_spline };

struct GltfSampler {
  std::vector<double> times;   // strictly increasing, seconds
  std::vector<double> values;  // components per key (times 3 for cubic_spline: in-tangent, value, out-tangent)
  int components = 1;
  GltfInterpolation interpolation = GltfInterpolation::linear;
};

// A sampler's interpolation name; an absent one ("") is LINEAR. Empty for an unknown name.
std::optional<GltfInterpolation> interpolation_from_name(std::string_view name);

// What is wrong with a sampler read from a file, for the readers' messages: `field` is
// "input" (the key times) or "output" (the values).
struct SamplerProblem {
  std::string field;
  std::string text;
};
// Checks what evaluate_sampler relies on: at least one key, the values the key count and
// interpolation need, finite and strictly increasing times, finite values.
std::optional<SamplerProblem> sampler_problem(const GltfSampler& sampler);

// A glTF node's local transform from its properties: T * R * S (glTF 2.0, section 3.5.3).
glm::dmat4 trs_matrix(const glm::dvec3& translation, const glm::dquat& rotation, const glm::dvec3& scale);

// Evaluates a sampler at t; `components` doubles. `rotation`: the values are
// quaternions [x, y, z, w], slerped when LINEAR (not normalised otherwise).
std::vector<double> evaluate_sampler(const GltfSampler& sampler, double t, bool rotation);

}  // namespace camanim
