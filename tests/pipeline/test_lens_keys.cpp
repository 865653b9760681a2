// Lens keys rendered: a focus pull makes the keyed target sharp at its key,
// focus "auto" focuses on the image centre's surface, and the shutter reaches
// the settings text and the fingerprints only when it is on.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "camanim/base/files.hpp"
#include "camanim/pipeline/shot_fingerprint.hpp"
#include "camanim/pipeline/shot_session.hpp"
#include "camanim/render/renderer.hpp"
#include "render/test_scenes.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = CAMANIM_SOURCE_DIR;

// Two glowing vertical bars: one 2 m ahead and left, one 6 m ahead and right.
Scene two_bars() {
  MeshPrimitive bars;
  for (const auto& [x, z] : {std::pair{-0.3f, -2.0f}, std::pair{0.9f, -6.0f}}) {
    const auto base = static_cast<std::uint32_t>(bars.positions.size());
    for (const glm::vec3& p : {glm::vec3(x - 0.05f, -1.0f, z), glm::vec3(x + 0.05f, -1.0f, z), glm::vec3(x + 0.05f, 1.0f, z),
                               glm::vec3(x - 0.05f, 1.0f, z)}) {
      bars.positions.push_back(p);
      bars.normals.push_back({0.0f, 0.0f, 1.0f});
    }
    bars.indices.insert(bars.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  Material glowing;
  glowing.base_color_factor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  glowing.emissive_factor = glm::vec3(1.0f);
  glowing.double_sided = true;
  return testing::single_mesh_scene(bars, glowing);
}

// The steepest step between neighbouring pixels of the middle row within [x0, x1): an edge's sharpness.
double local_contrast(const FrameBuffer& image, int x0, int x1) {
  const int y = image.height / 2;
  double steepest = 0.0;
  for (int x = x0; x + 1 < x1; ++x) {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 4;
    steepest = std::max(steepest, static_cast<double>(std::abs(image.rgba[i + 4] - image.rgba[i])));
  }
  return steepest;
}

}  // namespace

TEST_CASE("lens keys: a focus pull makes the keyed target sharp at its key", "[render][lens]") {
  const TempFolder folder("focus_pull");
  const fs::path file = folder / "pull.json";
  write_file_atomically(file, R"({"fps": 4, "resolution": [160, 120], "vfov": 40, "aperture_radius": 0.08, "keyframes": [
    {"time": 0, "position": [0, 0, 0], "rotation": [0, 0, 0, 1], "focus_distance": 2},
    {"time": 1, "position": [0, 0, 0], "rotation": [0, 0, 0, 1], "focus_distance": 6}]})");
  ShotSpec spec;
  spec.scene_file = file;
  spec.path_file = file;
  const ShotPlan plan(spec);
  REQUIRE(plan.camera(0).focus_distance == 2.0);
  REQUIRE(plan.camera(4).focus_distance == 6.0);
  const Scene scene = two_bars();
  RenderSettings settings;
  settings.integrator = Integrator::eyelight;
  settings.spp = 64;
  const RenderScene render_scene(scene, settings.lighting);
  const FrameBuffer near_focus = render_frame(render_scene, plan.camera(0), settings, 0);
  const FrameBuffer far_focus = render_frame(render_scene, plan.camera(4), settings, 4);
  // The near bar spans x ~ 51..59, the far one ~ 103..106 (at 160 px, vfov 40).
  const double near_sharp = local_contrast(near_focus, 40, 80), near_blurred = local_contrast(far_focus, 40, 80);
  const double far_sharp = local_contrast(far_focus, 85, 115), far_blurred = local_contrast(near_focus, 85, 115);
  INFO("near bar " << near_sharp << " in focus, " << near_blurred << " out; far bar " << far_sharp << " in focus, " << far_blurred << " out");
  CHECK(near_sharp > 2.0 * near_blurred);
  CHECK(far_sharp > 2.0 * far_blurred);
  CHECK(near_sharp > 0.3);  // a sharp edge of a bar of brightness ~1 under the 1.5 px filter
  CHECK(far_sharp > 0.3);
}

TEST_CASE("lens keys: focus auto focuses on the surface at the image centre", "[render][lens]") {
  const TempFolder folder("focus_auto");
  nlohmann::json path = nlohmann::json::parse(read_input_file(kSource / "paths" / "flythrough.json", "test"));
  path["resolution"] = {32, 18};
  path["aperture_radius"] = 0.05;
  path["focus"] = "auto";
  write_file_atomically(folder / "auto.json", path.dump(2));
  ShotSpec spec;
  spec.scene_file = kSource / "scenes" / "colonnade.glb";
  spec.path_file = folder / "auto.json";
  spec.settings.integrator = Integrator::eyelight;
  spec.frames = "40";
  SceneLibrary library;
  std::ostringstream log;
  const ShotSession session(ShotPlan(spec), library, log);
  const FrameCamera planned = session.plan().camera(40);
  CHECK(planned.focus_distance == kAutoFocusMissMetres);  // before the scene is known
  const std::optional<double> depth = centre_depth(session.render_scene(), planned);
  REQUIRE(depth);
  const RenderedFrame frame = session.render(40);
  CHECK(frame.camera.focus_distance == *depth);
  CHECK(*depth < 100.0);
  // The same again: one ray, no randomness.
  CHECK(session.render(40).image.rgba == frame.image.rgba);
}

TEST_CASE("shutter: settings text and fingerprints change only when the shutter is on", "[render][motion]") {
  ShotSpec spec;
  spec.scene_file = kSource / "scenes" / "colonnade.glb";
  spec.path_file = kSource / "paths" / "flythrough.json";
  spec.width = 32;
  spec.height = 18;
  const ShotPlan still(spec);
  CHECK(shot_settings_text(still).find("shutter") == std::string::npos);
  spec.shutter.open = 0.5;
  const ShotPlan open(spec);
  CHECK(shot_settings_text(open).find("shutter=0.5") != std::string::npos);
  CHECK(shot_settings_text(open).find("shutter_position=center") != std::string::npos);
  spec.shutter.rolling = 0.25;
  const ShotPlan rolling(spec);
  CHECK(shot_settings_text(rolling).find("rolling_shutter=0.25") != std::string::npos);
  const ShotFingerprints a(still, ""), b(open, ""), c(rolling, "");
  CHECK(a.of(30) != b.of(30));
  CHECK(b.of(30) != c.of(30));
  CHECK(b.of(30) == ShotFingerprints(ShotPlan(open.spec()), "").of(30));
}
