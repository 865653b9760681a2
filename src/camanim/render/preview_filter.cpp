#include "camanim/render/preview_filter.hpp"

#include <cmath>

#include "camanim/render/sampling.hpp"

namespace camanim::render {

namespace {

// Normals at more than about 45 degrees never mix (a wall and the floor);
// fluted columns and gentle curves do, with less weight.
constexpr float kFilterFacing = 0.7f;

// The filter's weight of `tap` for `centre`: zero off the centre's surface,
// falling with the angle between their normals and the tap's distance from the centre's plane.
float guide_weight(const PreviewPixel& centre, const PreviewPixel& tap) {
  if (tap.members == 0) return 0.0f;
  const float facing = glm::dot(centre.normal, tap.normal);
  if (facing <= kFilterFacing) return 0.0f;
  const float plane = std::abs(glm::dot(centre.normal, tap.position - centre.position));
  if (plane >= centre.tolerance) return 0.0f;
  const float alike = (facing - kFilterFacing) / (1.0f - kFilterFacing);
  const float closeness = 1.0f - plane / centre.tolerance;
  return alike * alike * closeness * closeness;
}

PreviewTerms raw_terms(const PreviewPixel& pixel) {
  return pixel.traced ? PreviewTerms(pixel.sampled, pixel.occlusion) : PreviewTerms(0.0f, 0.0f, 0.0f, -1.0f);
}

// Filters `terms_at` (raw or already filtered across) along (step_x, step_y)
// around (x, y); the frame's edge clips the taps. With `trim`, the sampled
// light's brightest tap is left out when it exceeds kOutlier times the mean of
// the others: a rare emitter sample close to its emitter (a firefly) would
// otherwise spread into a visible square.
constexpr float kOutlier = 4.0f;
template <class TermsAt>
PreviewTerms filter_along(const PreviewImage& image, int frame_width, int frame_height, int x, int y, int step_x, int step_y,
                          bool trim, TermsAt terms_at) {
  const PreviewPixel& centre = image.at(x, y);
  PreviewTerms sum(0.0f);
  float weights = 0.0f;
  glm::vec3 brightest(0.0f);
  float brightest_weight = 0.0f, brightest_luminance = -1.0f;
  int taps = 0;
  for (int k = -kPreviewFilterRadius; k <= kPreviewFilterRadius; ++k) {
    const int tx = x + k * step_x, ty = y + k * step_y;
    if (tx < 0 || ty < 0 || tx >= frame_width || ty >= frame_height) continue;
    const float weight = guide_weight(centre, image.at(tx, ty));
    if (weight <= 0.0f) continue;
    const PreviewTerms terms = terms_at(tx, ty);
    if (terms.w < 0.0f) continue;
    sum += weight * terms;
    weights += weight;
    ++taps;
    const float brightness = luminance(glm::vec3(terms));
    if (brightness > brightest_luminance) {
      brightest_luminance = brightness;
      brightest = glm::vec3(terms);
      brightest_weight = weight;
    }
  }
  if (!(weights > 0.0f)) return PreviewTerms(0.0f, 0.0f, 0.0f, -1.0f);
  PreviewTerms result = sum / weights;
  if (trim && taps >= 3) {
    const float rest_weights = weights - brightest_weight;
    const glm::vec3 rest = glm::vec3(sum) - brightest_weight * brightest;
    if (rest_weights > 0.0f && brightest_luminance > kOutlier * luminance(rest) / rest_weights + 1e-6f)
      result = PreviewTerms(rest / rest_weights, result.w);
  }
  return result;
}

}  // namespace

PreviewTerms filter_preview_row(const PreviewImage& image, int frame_width, int frame_height, int x, int y) {
  return filter_along(image, frame_width, frame_height, x, y, 1, 0, true, [&](int tx, int ty) { return raw_terms(image.at(tx, ty)); });
}

PreviewTerms filter_preview_column(const PreviewImage& image, const std::vector<PreviewTerms>& across, int frame_width,
                                   int frame_height, int x, int y) {
  return filter_along(image, frame_width, frame_height, x, y, 0, 1, false,
                      [&](int tx, int ty) { return across[image.index(tx, ty)]; });
}

glm::vec4 compose_preview(const PreviewPixel& pixel, const PreviewTerms& filtered) {
  glm::vec3 radiance = pixel.fixed;
  // Missing terms (a principal group with no traced neighbour on its surface): unoccluded, no sampled light.
  if (pixel.members > 0)
    radiance += static_cast<float>(pixel.members) *
                (filtered.w < 0.0f ? pixel.ambient
                                   : pixel.ambient * filtered.w + (pixel.filter_light ? pixel.reflectance * glm::vec3(filtered) : glm::vec3(0.0f)));
  const float n = pixel.count > 0 ? static_cast<float>(pixel.count) : 1.0f;
  return {radiance / n, static_cast<float>(pixel.covered) / n};
}

}  // namespace camanim::render
