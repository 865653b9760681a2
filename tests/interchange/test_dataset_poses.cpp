// Dataset poses: each exported file is read back here, independently of the
// exporter, and used to project points the way its own tool does; the pixel
// must equal camanim's FrameCamera projection within 1e-6 px.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/interchange/dataset_poses.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/shot.hpp"

using namespace camanim;
using Json = nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A row-major 3x3 rotation from a unit quaternion (Hamilton, w first).
std::array<std::array<double, 3>, 3> rotation_matrix(double w, double x, double y, double z) {
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

struct Fixture {
  CameraPath path = load_path_file(std::string(CAMANIM_SOURCE_DIR) + "/tests/cli/data/example.json");
  Shot shot{path};
  DatasetOptions options;
  Fixture() {
    options.width = 64;
    options.height = 40;
    for (int f = 0; f < shot.frame_count(); ++f) options.frames.push_back(f);
  }
  FrameCamera camera(int frame) const { return make_frame_camera(shot.sample(frame).pose, options.width, options.height); }
  // World points spread in front of the camera: off-centre, near and far.
  std::vector<glm::dvec3> points(const FrameCamera& c) const {
    std::vector<glm::dvec3> out;
    for (const double depth : {0.7, 3.0, 25.0})
      for (const double sx : {-0.4, 0.1, 0.35})
        for (const double sy : {-0.3, 0.2}) out.push_back(c.origin + depth * (c.forward + sx * c.right + sy * c.up));
    return out;
  }
};

std::vector<std::string> data_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("dataset poses: nerfstudio transforms.json projects as camanim does", "[unit][interchange]") {
  const Fixture fixture;
  const auto files = export_dataset_poses(fixture.shot, DatasetFormat::nerfstudio, fixture.options);
  REQUIRE(files.size() == 1);
  CHECK(files[0].name == "transforms.json");
  const Json transforms = Json::parse(files[0].contents);
  CHECK(transforms["camera_model"] == "OPENCV");
  CHECK(transforms["k1"] == 0.0);
  REQUIRE(transforms["frames"].size() == fixture.options.frames.size());
  CHECK(transforms["frames"][3]["file_path"] == "frame_0003.png");
  double worst = 0.0;
  for (std::size_t i = 0; i < transforms["frames"].size(); ++i) {
    const Json& frame = transforms["frames"][i];
    // The vfov changes along this path, so every frame carries its intrinsics.
    const double fx = frame.at("fl_x"), fy = frame.at("fl_y"), cx = frame.at("cx"), cy = frame.at("cy");
    const auto& m = frame["transform_matrix"];
    const FrameCamera camera = fixture.camera(static_cast<int>(i));
    for (const glm::dvec3& p : fixture.points(camera)) {
      // OpenGL camera-to-world [R | C]: camera coordinates are R^T (p - C); x right, y up, z back.
      const double d[3] = {p.x - m[0][3].get<double>(), p.y - m[1][3].get<double>(), p.z - m[2][3].get<double>()};
      double c[3] = {0, 0, 0};
      for (int axis = 0; axis < 3; ++axis)
        for (int r = 0; r < 3; ++r) c[axis] += m[r][axis].get<double>() * d[r];
      const double u = cx + fx * c[0] / -c[2], v = cy - fy * c[1] / -c[2];
      const auto expected = project_point(camera, p);
      REQUIRE(expected);
      worst = std::max({worst, std::abs(u - expected->pixel.x), std::abs(v - expected->pixel.y)});
    }
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("dataset poses: COLMAP cameras.txt and images.txt project as camanim does", "[unit][interchange]") {
  const Fixture fixture;
  const auto files = export_dataset_poses(fixture.shot, DatasetFormat::colmap, fixture.options);
  REQUIRE(files.size() == 3);
  std::map<int, std::array<double, 4>> cameras;  // id -> fx fy cx cy
  for (const std::string& line : data_lines(files[0].contents)) {
    std::istringstream row(line);
    int id = 0, width = 0, height = 0;
    std::string model;
    std::array<double, 4> k{};
    row >> id >> model >> width >> height >> k[0] >> k[1] >> k[2] >> k[3];
    CHECK(model == "PINHOLE");
    CHECK(width == 64);
    CHECK(height == 40);
    cameras[id] = k;
  }
  const std::vector<std::string> images = data_lines(files[1].contents);
  REQUIRE(images.size() == fixture.options.frames.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < images.size(); ++i) {
    std::istringstream row(images[i]);
    int image_id = 0, camera_id = 0;
    double qw, qx, qy, qz, tx, ty, tz;
    std::string name;
    row >> image_id >> qw >> qx >> qy >> qz >> tx >> ty >> tz >> camera_id >> name;
    CHECK(image_id == static_cast<int>(i) + 1);
    const auto [fx, fy, cx, cy] = cameras.at(camera_id);
    const auto r = rotation_matrix(qw, qx, qy, qz);
    const FrameCamera camera = fixture.camera(static_cast<int>(i));
    for (const glm::dvec3& p : fixture.points(camera)) {
      // COLMAP: x_cam = R p + t in OpenCV axes; u = fx x / z + cx, v = fy y / z + cy.
      const double w[3] = {p.x, p.y, p.z};
      double c[3] = {tx, ty, tz};
      for (int row_index = 0; row_index < 3; ++row_index)
        for (int k = 0; k < 3; ++k) c[row_index] += r[row_index][k] * w[k];
      REQUIRE(c[2] > 0.0);
      const double u = fx * c[0] / c[2] + cx, v = fy * c[1] / c[2] + cy;
      const auto expected = project_point(camera, p);
      worst = std::max({worst, std::abs(u - expected->pixel.x), std::abs(v - expected->pixel.y)});
    }
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("dataset poses: TUM trajectories are camera-to-world in OpenCV axes", "[unit][interchange]") {
  const Fixture fixture;
  const auto files = export_dataset_poses(fixture.shot, DatasetFormat::tum, fixture.options);
  const std::vector<std::string> lines = data_lines(files.at(0).contents);
  REQUIRE(lines.size() == fixture.options.frames.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::istringstream row(lines[i]);
    double time, tx, ty, tz, qx, qy, qz, qw;
    row >> time >> tx >> ty >> tz >> qx >> qy >> qz >> qw;
    const PathSample sample = fixture.shot.sample(static_cast<int>(i));
    CHECK(time == sample.time);
    // TUM has no intrinsics: the pinhole comes from the path's vfov, written out here.
    const double fy = 0.5 * fixture.options.height / std::tan(sample.pose.vfov_degrees * kPi / 360.0);
    const auto r = rotation_matrix(qw, qx, qy, qz);  // camera-to-world
    const FrameCamera camera = fixture.camera(static_cast<int>(i));
    for (const glm::dvec3& p : fixture.points(camera)) {
      const double d[3] = {p.x - tx, p.y - ty, p.z - tz};
      double c[3] = {0, 0, 0};
      for (int axis = 0; axis < 3; ++axis)
        for (int k = 0; k < 3; ++k) c[axis] += r[k][axis] * d[k];  // R^T d
      const double u = fy * c[0] / c[2] + 32.0, v = fy * c[1] / c[2] + 20.0;
      const auto expected = project_point(camera, p);
      worst = std::max({worst, std::abs(u - expected->pixel.x), std::abs(v - expected->pixel.y)});
    }
  }
  CHECK(worst < 1e-6);
}
