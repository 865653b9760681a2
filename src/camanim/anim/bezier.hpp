// Bezier curves of any degree: de Casteljau evaluation, the Bernstein form and the
// derivative (hodograph) that the splines are built on (docs/splines.md).
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <span>
#include <vector>

namespace camanim {

// (1 - u) a + u b: de Casteljau's blending step for scalars and vectors.
struct LinearLerp {
  template <class T>
  T operator()(const T& a, const T& b, double u) const {
    return (1.0 - u) * a + u * b;
  }
};

// de Casteljau on a fixed-size control polygon: repeatedly blend neighbours,
// p_i^{k+1} = lerp(p_i^k, p_{i+1}^k, u), until one point is left.
// `lerp` swaps in another geometry (quaternions use (b a^-1)^u a).
template <class T, std::size_t N, class Lerp = LinearLerp>
T de_casteljau(const std::array<T, N>& controls, double u, Lerp lerp = {}) {
  static_assert(N >= 1);
  std::array<T, N> level = controls;
  for (std::size_t size = N - 1; size > 0; --size) {
    for (std::size_t i = 0; i < size; ++i) level[i] = lerp(level[i], level[i + 1], u);
  }
  return level[0];
}

// de Casteljau for any degree (controls.size() - 1).
template <class T, class Lerp = LinearLerp>
T de_casteljau(std::span<const T> controls, double u, Lerp lerp = {}) {
  assert(!controls.empty());
  std::vector<T> level(controls.begin(), controls.end());
  for (std::size_t size = level.size() - 1; size > 0; --size) {
    for (std::size_t i = 0; i < size; ++i) level[i] = lerp(level[i], level[i + 1], u);
  }
  return level[0];
}

// Binomial coefficient C(n, i) as a double (exact for the degrees used here).
double binomial(int n, int i);

// Bernstein basis B_i^n(u) = C(n, i) u^i (1 - u)^(n - i).
double bernstein(int degree, int i, double u);

// Bernstein form c(u) = sum_i p_i B_i^n(u); equal to de Casteljau for linear values.
template <class T>
T eval_bernstein(std::span<const T> controls, double u) {
  assert(!controls.empty());
  const int degree = static_cast<int>(controls.size()) - 1;
  T sum = controls[0] * bernstein(degree, 0, u);
  for (int i = 1; i <= degree; ++i) sum += controls[static_cast<std::size_t>(i)] * bernstein(degree, i, u);
  return sum;
}

// dc/du = n sum_i (p_{i+1} - p_i) B_i^{n-1}(u); for a cubic this gives the end
// tangents c'(0) = 3 (p1 - p0) and c'(1) = 3 (p3 - p2). Degree 0 has derivative zero.
template <class T>
T bezier_derivative(std::span<const T> controls, double u) {
  assert(!controls.empty());
  const int degree = static_cast<int>(controls.size()) - 1;
  T sum = controls[0] * 0.0;
  for (int i = 0; i < degree; ++i) {
    const auto k = static_cast<std::size_t>(i);
    sum += (controls[k + 1] - controls[k]) * bernstein(degree - 1, i, u);
  }
  return sum * static_cast<double>(degree);
}

template <class T, std::size_t N>
T bezier_derivative(const std::array<T, N>& controls, double u) {
  return bezier_derivative(std::span<const T>(controls), u);
}

}  // namespace camanim
