// An animated instance's transform over a frame's exposure, in the form Embree
// interpolates (RTCQuaternionDecomposition): M = T * R * S with S upper
// triangular (scale and shear), T and S interpolated linearly and R by slerp
// between evenly spaced time steps over ray time [0, 1]. Shading evaluates the
// same interpolation at a hit's time, so what is hit and what is shaded agree.
#pragma once

#include <functional>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace camanim::render {

struct TransformStep {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit; hemisphere-aligned with the previous step
  glm::mat3 scale_shear{1.0f};                 // upper triangular (column-major: [c][r], r <= c)
};

// T * R * S of an affine transform (Gram-Schmidt QR of its 3x3 part; a mirror
// goes into S's last diagonal entry, so R stays a rotation).
TransformStep decompose_transform(const glm::dmat4& world_from_object);
glm::mat4 compose_transform(const TransformStep& step);

// The transform at ray time `time` in [0, 1] over `steps` (at least one).
TransformStep interpolate_steps(const std::vector<TransformStep>& steps, float time);

// The largest interpolation error that the time steps may leave, as a fraction
// of the instance's size (the diagonal of its object-space bounds, transformed).
inline constexpr double kMaxInstanceMotionError = 2e-4;
inline constexpr int kMaxInstanceTimeSteps = 129;  // RTC_MAX_TIME_STEP_COUNT

// Time steps for an instance whose exact transform at window fraction w is
// `exact(w)`: one step when `instant`; otherwise 2, 3, 5, 9, ... steps until
// the interpolation between them stays within kMaxInstanceMotionError of
// exact at every interval's midpoint for the corners of `lower`..`upper`
// (object-space bounds), or kMaxInstanceTimeSteps.
std::vector<TransformStep> instance_time_steps(const std::function<glm::dmat4(double)>& exact, bool instant,
                                               const glm::vec3& lower, const glm::vec3& upper);

}  // namespace camanim::render
