#include "camanim/render/camera_coverage.hpp"

#include <algorithm>
#include <cmath>

namespace camanim::render {

namespace {

// A vertex on the film, in pixels, with how far rounding may move what Embree sees of it.
struct FilmPoint {
  double x = 0.0, y = 0.0;
  double depth = 0.0;   // along the camera's forward axis
  double slack = 0.0;   // the rounding margin in pixels
  double tolerance = 0.0;  // world units: a depth within it counts as on the camera plane
};

// Rounding the world-space vertices (float transforms, float storage) and the float
// camera rays moves them by about 1e-7 relative; 1e-5 keeps a hundredfold margin.
constexpr double kRelativeError = 1e-5;

class FilmProjection {
 public:
  explicit FilmProjection(const FrameCamera& camera)
      : camera_(camera),
        half_width_(camera.tan_half_vfov * camera.aspect()),
        pixels_x_(0.5 * camera.width / half_width_),
        pixels_y_(0.5 * camera.height / camera.tan_half_vfov),
        origin_magnitude_(std::max({std::abs(camera.origin.x), std::abs(camera.origin.y), std::abs(camera.origin.z)})) {}

  FilmPoint project(const glm::dvec3& world) const {
    FilmPoint point;
    const glm::dvec3 d = world - camera_.origin;
    point.depth = glm::dot(d, camera_.forward);
    const double magnitude = std::max({1.0, origin_magnitude_, std::abs(world.x), std::abs(world.y), std::abs(world.z)});
    point.tolerance = kRelativeError * magnitude;
    if (!(point.depth > point.tolerance)) return point;
    const double film_x = glm::dot(d, camera_.right) / point.depth;
    const double film_y = glm::dot(d, camera_.up) / point.depth;
    point.x = (film_x + half_width_) * pixels_x_;
    point.y = (camera_.tan_half_vfov - film_y) * pixels_y_;
    const double film_error = (point.tolerance / point.depth + kRelativeError) * (1.0 + std::abs(film_x) + std::abs(film_y));
    point.slack = 1.0 + film_error * std::max(pixels_x_, pixels_y_);
    return point;
  }

 private:
  const FrameCamera& camera_;
  double half_width_, pixels_x_, pixels_y_;
  double origin_magnitude_;
};

// The pixels whose samples reach film positions [lower, upper] along one axis, clamped to [0, size).
bool pixel_span(double lower, double upper, double reach, int size, int& first, int& last) {
  if (std::isnan(lower) || std::isnan(upper)) {  // never from finite vertices; every pixel, to stay safe
    first = 0;
    last = size - 1;
    return true;
  }
  const double a = std::ceil(lower - 0.5 - reach), b = std::floor(upper - 0.5 + reach);
  if (!(a <= b) || b < 0.0 || a > size - 1.0) return false;
  first = static_cast<int>(std::max(a, 0.0));
  last = static_cast<int>(std::min(b, size - 1.0));
  return true;
}

}  // namespace

CameraCoverage::CameraCoverage(const SceneGeometry& geometry, const FrameCamera& camera, double filter_radius)
    : width_(camera.width) {
  const FilmProjection projection(camera);
  const int width = camera.width, height = camera.height;
  // Rectangles are added to a difference table and summed once: O(triangles + pixels)
  // however large they are on the film.
  const auto stride = static_cast<std::size_t>(width) + 1;
  std::vector<std::int32_t> difference(stride * (static_cast<std::size_t>(height) + 1), 0);
  const auto at = [&](int x, int y) -> std::int32_t& {
    return difference[static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(x)];
  };
  std::vector<FilmPoint> film;
  const Scene& scene = geometry.scene();
  for (const InstanceShading& instance : geometry.instances()) {
    const glm::dmat4 world_from_object(instance.world_from_object);
    for (const MeshPrimitive& primitive : scene.meshes[static_cast<std::size_t>(instance.mesh)].primitives) {
      film.resize(primitive.positions.size());
      for (std::size_t v = 0; v < film.size(); ++v)
        film[v] = projection.project(glm::dvec3(world_from_object * glm::dvec4(glm::dvec3(primitive.positions[v]), 1.0)));
      for (std::size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
        const FilmPoint& a = film[primitive.indices[i]];
        const FilmPoint& b = film[primitive.indices[i + 1]];
        const FilmPoint& c = film[primitive.indices[i + 2]];
        // Camera rays only reach points in front of the camera plane.
        if (a.depth < -a.tolerance && b.depth < -b.tolerance && c.depth < -c.tolerance) continue;
        if (!(a.depth > a.tolerance && b.depth > b.tolerance && c.depth > c.tolerance)) {
          may_hit_.clear();  // it reaches behind the camera: its projection is unbounded
          return;
        }
        const double slack = std::max({a.slack, b.slack, c.slack});
        int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
        if (!pixel_span(std::min({a.x, b.x, c.x}) - slack, std::max({a.x, b.x, c.x}) + slack, filter_radius, width, x0, x1) ||
            !pixel_span(std::min({a.y, b.y, c.y}) - slack, std::max({a.y, b.y, c.y}) + slack, filter_radius, height, y0, y1))
          continue;
        ++at(x0, y0);
        --at(x1 + 1, y0);
        --at(x0, y1 + 1);
        ++at(x1 + 1, y1 + 1);
      }
    }
  }
  may_hit_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  std::vector<std::int32_t> column(static_cast<std::size_t>(width), 0);  // running sums down each column
  for (int y = 0; y < height; ++y) {
    std::int32_t row = 0;
    for (int x = 0; x < width; ++x) {
      row += at(x, y);
      column[static_cast<std::size_t>(x)] += row;
      may_hit_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
          column[static_cast<std::size_t>(x)] != 0 ? 1 : 0;
    }
  }
}

std::size_t CameraCoverage::sky_pixels() const {
  return static_cast<std::size_t>(std::count(may_hit_.begin(), may_hit_.end(), std::uint8_t{0}));
}

}  // namespace camanim::render
