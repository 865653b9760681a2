// Overview and frame-overlay layout, checked from the drawing's own layout
// data: labels never overlap each other, the caption, the legend or a marker,
// and stay inside the image at every size; the top view is north-up; scale
// bars are round; markers shrink with distance.
#include <catch2/catch.hpp>

#include <filesystem>
#include <vector>

#include "camanim/overlay/display_units.hpp"
#include "camanim/overlay/label_layout.hpp"
#include "camanim/overlay/overview_annotations.hpp"
#include "camanim/overlay/path_overlay.hpp"
#include "camanim/path/path_file.hpp"

using namespace camanim;
namespace fs = std::filesystem;

namespace {

void check_layout(const OverlayLayout& layout) {
  for (std::size_t i = 0; i < layout.labels.size(); ++i) {
    const PlacedLabel& label = layout.labels[i];
    INFO("label '" << label.text << "' at (" << label.box.corner0.x << ", " << label.box.corner0.y << ")-(" << label.box.corner1.x
                   << ", " << label.box.corner1.y << ") in " << layout.width << "x" << layout.height);
    CHECK(inside(label.box, layout.width, layout.height));
    for (std::size_t j = i + 1; j < layout.labels.size(); ++j) {
      INFO("and label '" << layout.labels[j].text << "'");
      CHECK_FALSE(overlaps(label.box, layout.labels[j].box));
    }
    for (const TextBox& obstacle : layout.obstacles) CHECK_FALSE(overlaps(label.box, obstacle));
  }
}

struct Flythrough {
  CameraPath path = load_path_file(fs::path(CAMANIM_SOURCE_DIR) / "paths" / "flythrough.json");
  Shot shot{path};
  PathPlot plot = plot_path(path, shot);

  std::vector<glm::dvec3> points() const {
    std::vector<glm::dvec3> points;
    for (const PlotSample& sample : plot.samples) points.push_back(sample.position);
    return points;
  }
};

}  // namespace

TEST_CASE("overlay layout: labels crowded on one point never overlap and stay inside", "[unit][overlay-layout]") {
  LabelLayout layout(200, 100);
  layout.add_obstacle({{0.0, 0.0}, {200.0, 20.0}});  // a caption band
  std::vector<TextBox> boxes;
  for (int i = 0; i < 30; ++i)
    if (const auto box = layout.place({100.0, 50.0}, {40.0, 12.0}, 6.0)) boxes.push_back(*box);
  CHECK(boxes.size() >= 6);  // the rings round the point hold several
  CHECK(boxes.size() < 30);  // and then room runs out: the rest are refused, not stacked
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    CHECK(inside(boxes[i], 200, 100));
    CHECK_FALSE(overlaps(boxes[i], layout.obstacles().front()));
    for (std::size_t j = i + 1; j < boxes.size(); ++j) CHECK_FALSE(overlaps(boxes[i], boxes[j]));
  }
  // The first label goes to the preferred spot: up and to the right, touching the offset.
  CHECK(boxes.front().corner0.x == Approx(100.0 + 6.0 * 0.7071).margin(0.5));
  CHECK(boxes.front().corner1.y == Approx(50.0 - 6.0 * 0.7071).margin(0.5));
}

TEST_CASE("overlay layout: scale bars are 1, 2 or 5 times a power of ten", "[unit][overlay-layout]") {
  CHECK(round_length_below(7.3) == Approx(5.0));
  CHECK(round_length_below(19.9) == Approx(10.0));
  CHECK(round_length_below(2.0) == Approx(2.0));
  CHECK(round_length_below(0.031) == Approx(0.02));
  CHECK(round_length_below(480.0) == Approx(200.0));
  REQUIRE(parse_length_unit("mm"));
  CHECK(parse_length_unit("mm")->metres == Approx(0.001));
  CHECK_FALSE(parse_length_unit("furlong"));
  CHECK(format_length(200.0, 0, *parse_length_unit("mm")) == "200 mm");
  CHECK(speed_unit(*parse_length_unit("mm")) == "mm/s");
}

TEST_CASE("overlay layout: captions wrap into lines that fit and drop file names first", "[unit][overlay-layout]") {
  const std::vector<std::string> items{"a_rather_long_scene_name.glb", "path.json", "top view", "289 frames at 24 fps", "12.00 s"};
  const std::vector<std::string> wide = pack_caption(items, 12, 2000.0, 2);
  REQUIRE(wide.size() == 1);
  CHECK(wide[0] == "a_rather_long_scene_name.glb  |  path.json  |  top view  |  289 frames at 24 fps  |  12.00 s");
  const std::vector<std::string> narrow = pack_caption(items, 12, 200.0, 2);
  REQUIRE(narrow.size() <= 2);
  CHECK(narrow.back().find("12.00 s") != std::string::npos);  // the numbers stay
  for (const std::string& line : narrow) CHECK(line.find("a_rather_long") == std::string::npos);
}

TEST_CASE("overlay layout: the top view is north-up whatever the shape of the shot", "[unit][overlay-layout]") {
  // Long along Z (the old top view turned such shots a quarter), and long along X.
  for (const std::vector<glm::dvec3>& framed :
       {std::vector<glm::dvec3>{{-2.0, 0.0, -30.0}, {2.0, 3.0, 30.0}}, std::vector<glm::dvec3>{{-30.0, 0.0, -2.0}, {30.0, 3.0, 2.0}}}) {
    const FrameCamera top = frame_overview(OverviewView::top, framed, 320, 180);
    const auto centre = project_point(top, {0.0, 0.0, 0.0});
    const auto east = project_point(top, {1.0, 0.0, 0.0});
    const auto north = project_point(top, {0.0, 0.0, -1.0});
    REQUIRE((centre && east && north));
    CHECK(east->pixel.x > centre->pixel.x + 1.0);  // +X to the right
    CHECK(std::abs(east->pixel.y - centre->pixel.y) < 1e-6);
    CHECK(north->pixel.y < centre->pixel.y - 1.0);  // -Z up
    CHECK(std::abs(north->pixel.x - centre->pixel.x) < 1e-6);
    CHECK(glm::dot(top.forward, glm::dvec3(0.0, -1.0, 0.0)) == Approx(1.0));
  }
}

TEST_CASE("overlay layout: overview labels never overlap at 320x180 and 1280x720", "[unit][overlay-layout]") {
  const Flythrough shot;
  const std::vector<glm::dvec3> points = shot.points();
  for (const auto& [width, height] : {std::pair{320, 180}, std::pair{640, 360}, std::pair{1280, 720}, std::pair{1920, 1080}}) {
    for (const OverviewViewInfo& view : kOverviewViews) {
      INFO(view.name << " at " << width << "x" << height);
      OverviewOverlayOptions options;
      options.caption = describe_shot("colonnade.glb", "flythrough.json", shot.shot, shot.plot);
      options.caption.insert(options.caption.begin() + 2, std::string(view.name) + " view");
      const Projection projection = view.value == OverviewView::three_quarter ? Projection::perspective : Projection::orthographic;
      const FrameMargins margins = overview_margins(width, height, projection, shot.plot, options);
      const FrameCamera camera = frame_overview(view.value, points, width, height, margins);
      OverlayLayout layout;
      const Canvas canvas = draw_overview_overlay(camera, shot.path, shot.shot, shot.plot, {}, options, &layout);
      CHECK(canvas.width == width);
      check_layout(layout);
      // Every key has a marker, and (with the short form as a fallback) nearly all get a label.
      CHECK(layout.markers.size() == shot.plot.keys.size());
      CHECK(layout.labels.size() + layout.dropped.size() == shot.plot.keys.size());
      CHECK(layout.dropped.size() <= shot.plot.keys.size() / 4);
      // The path stays clear of the caption and the legend: framed inside the margins.
      for (const glm::dvec3& p : points) {
        const auto pixel = project_point(camera, p);
        REQUIRE(pixel);
        CHECK(pixel->pixel.y >= margins.top * height - 0.5);
        CHECK(pixel->pixel.y <= (1.0 - margins.bottom) * height + 0.5);
      }
    }
  }
}

TEST_CASE("overlay layout: render --overlay path at 480x270 keeps key labels apart, far markers smaller",
          "[unit][overlay-layout]") {
  const Flythrough shot;
  int checked = 0;
  for (int frame = 0; frame < shot.shot.frame_count(); frame += 12) {
    INFO("frame " << frame);
    const FrameCamera camera = make_frame_camera(shot.shot.sample(frame).pose, 480, 270);
    OverlayLayout layout;
    draw_frame_overlay(camera, shot.path, shot.shot, frame, nullptr, {}, &layout);
    check_layout(layout);
    for (std::size_t i = 0; i < layout.markers.size(); ++i)
      for (std::size_t j = 0; j < layout.markers.size(); ++j)
        if (layout.markers[i].depth < layout.markers[j].depth) CHECK(layout.markers[i].radius >= layout.markers[j].radius);
    if (layout.markers.size() >= 2) ++checked;
  }
  CHECK(checked > 0);  // some frames see two keys or more
}

TEST_CASE("overlay layout: flagged frame ranges are drawn red along the path, with a legend entry", "[unit][overlay-layout]") {
  const Flythrough shot;
  const FrameCamera camera = frame_overview(OverviewView::top, shot.points(), 320, 180);
  const auto red_pixels = [&](const Canvas& canvas) {
    int count = 0;
    for (int y = 0; y < canvas.height; ++y)
      for (int x = 0; x < canvas.width; ++x) {
        const glm::vec4 c = canvas.at(x, y);
        count += c.a > 0.5f && c.r > 0.8f * c.a && c.g < 0.2f * c.a && c.b < 0.2f * c.a ? 1 : 0;
      }
    return count;
  };
  OverviewOverlayOptions options;
  options.colour_by = ColourBy::time;  // the time scale starts blue: red comes from the flags alone
  options.frustum_every = 0;
  OverlayLayout plain_layout, flagged_layout;
  const Canvas plain = draw_overview_overlay(camera, shot.path, shot.shot, shot.plot, {}, options, &plain_layout);
  options.flagged = {{0, 48}};
  const Canvas flagged = draw_overview_overlay(camera, shot.path, shot.shot, shot.plot, {}, options, &flagged_layout);
  CHECK(red_pixels(flagged) > red_pixels(plain) + 20);
  // The legend (the first obstacle reserved) is taller by its "flagged" row.
  const auto height = [](const TextBox& box) { return box.corner1.y - box.corner0.y; };
  CHECK(height(flagged_layout.obstacles.front()) > height(plain_layout.obstacles.front()));
}
