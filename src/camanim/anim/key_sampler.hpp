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

#include <vector>

namespace camanim {

enum class GltfInterpolation { step, linear, cubic_spline };

struct GltfSampler {
  std::vector<double> times;   // strictly increasing, seconds
  std::vector<double> values;  // components per key (times 3 for cubic_spline: in-tangent, value, out-tangent)
  int components = 1;
  GltfInterpolation interpolation = GltfInterpolation::linear;
};

// Evaluates a sampler at t; `components` doubles. `rotation`: the values are
// quaternions [x, y, z, w], slerped when LINEAR (not normalised otherwise).
std::vector<double> evaluate_sampler(const GltfSampler& sampler, double t, bool rotation);

}  // namespace camanim
