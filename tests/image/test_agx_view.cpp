// camanim's AgX-style view: the grey axis lands where sRGB puts mid-grey, the
// curve is smooth and monotone, and bright colours keep their hue on the way
// to white, where a per-channel curve skews them (docs/output.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "camanim/image/agx_view.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/image/srgb.hpp"

using namespace camanim;

namespace {

// Hue angle in degrees of a linear RGB colour (the hexagonal hue of HSV).
double hue_degrees(const float rgb[3]) {
  const double r = rgb[0], g = rgb[1], b = rgb[2];
  return std::atan2(std::sqrt(3.0) * (g - b), 2.0 * r - g - b) * 180.0 / 3.14159265358979;
}

double hue_drift(const float a[3], const float b[3]) {
  const double d = std::abs(hue_degrees(a) - hue_degrees(b));
  return std::min(d, 360.0 - d);
}

}  // namespace

TEST_CASE("agx: mid-grey lands on sRGB's code for 0.18, black and white at the ends", "[unit]") {
  const AgxView& view = agx_view();
  CHECK(srgb_oetf(view.curve(0.18f)) == Approx(AgxView::kMidGreyDisplay).margin(0.002));
  CHECK(view.curve(0.0f) == 0.0f);
  CHECK(view.curve(-1.0f) == 0.0f);
  CHECK(view.curve(0.18f * std::exp2(AgxView::kMinStops) * 0.5f) == 0.0f);
  CHECK(view.curve(0.18f * std::exp2(AgxView::kMaxStops) * 2.0f) == 1.0f);
  CHECK(view.curve(1e30f) == 1.0f);
  CHECK(view.curve(std::nanf("")) == 0.0f);
}

TEST_CASE("agx: the curve is monotone and its table matches the formulas", "[unit]") {
  const AgxView& view = agx_view();
  float previous = 0.0f;
  double worst = 0.0;
  for (double stops = -12.0; stops <= 8.0; stops += 1.0 / 256.0) {
    const auto x = static_cast<float>(0.18 * std::exp2(stops));
    const float value = view.curve(x);
    CHECK(value >= previous);
    previous = value;
    worst = std::max(worst, static_cast<double>(std::abs(srgb_oetf(value) - srgb_oetf(AgxView::curve_exact(x)))));
  }
  CHECK(worst < 0.02 / 255.0);  // far below an 8-bit step: the table moves no code that is not on a rounding edge
}

TEST_CASE("agx: a brightening gold keeps its hue where the per-channel ACES fit skews it", "[unit]") {
  const float gold[3] = {1.0f, 0.766f, 0.336f};
  double agx_worst = 0.0, aces_worst = 0.0;
  for (float gain = 0.25f; gain <= 16.0f; gain *= 2.0f) {
    const float exposed[3] = {gold[0] * gain, gold[1] * gain, gold[2] * gain};
    float agx[3], aces[3];
    agx_view().apply(exposed, agx);
    for (int c = 0; c < 3; ++c) aces[c] = tone_map_value(exposed[c], ToneMap::aces);
    agx_worst = std::max(agx_worst, hue_drift(agx, gold));
    aces_worst = std::max(aces_worst, hue_drift(aces, gold));
  }
  INFO("hue drift: agx " << agx_worst << " deg, aces " << aces_worst << " deg");
  CHECK(agx_worst < 10.0);
  CHECK(agx_worst < 0.5 * aces_worst);
}

TEST_CASE("agx: a very bright saturated red goes towards white instead of clipping at red", "[unit]") {
  const float red[3] = {40.0f, 0.0f, 0.0f};
  float display[3];
  agx_view().apply(red, display);
  CHECK(display[0] == Approx(1.0f).margin(1e-3));
  CHECK(display[1] > 0.3f);
  CHECK(display[2] > 0.3f);
  // A dim red keeps most of its saturation: the inset is undone after the curve.
  const float dim_red[3] = {0.1f, 0.0f, 0.0f};
  agx_view().apply(dim_red, display);
  CHECK(display[1] < 0.1f * display[0]);
}

TEST_CASE("agx: display_encode_rgb of a grey pixel is display_encode per channel", "[unit]") {
  for (const float grey : {0.0f, 0.01f, 0.18f, 0.9f, 5.0f}) {
    const float rgb[3] = {grey, grey, grey};
    float display[3];
    display_encode_rgb(rgb, ToneMap::agx, -0.5, display);
    for (const float value : display) CHECK(value == Approx(display_encode(grey, ToneMap::agx, -0.5)).margin(1e-5));
  }
}
