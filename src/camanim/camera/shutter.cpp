#include "camanim/camera/shutter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "camanim/base/name_table.hpp"
#include "camanim/base/text.hpp"

namespace camanim {

std::string_view to_string(ShutterPosition position) { return name_in(kShutterPositions, position); }

std::optional<ShutterPosition> parse_shutter_position(std::string_view name) { return value_in(kShutterPositions, name); }

ShutterCurve::ShutterCurve(std::vector<double> weights) : weights_(std::move(weights)) {
  if (weights_.size() < 2) throw std::invalid_argument("a shutter curve needs at least two weights");
  // The density is linear between weights w_i and w_{i+1} over a piece of width
  // 1 / pieces: its integral is the trapezoid (w_i + w_{i+1}) / 2 / pieces.
  const double pieces = static_cast<double>(weights_.size() - 1);
  cdf_.assign(weights_.size(), 0.0);
  for (std::size_t i = 1; i < weights_.size(); ++i) {
    if (!(weights_[i - 1] >= 0.0 && weights_[i] >= 0.0)) throw std::invalid_argument("shutter weights must be >= 0");
    cdf_[i] = cdf_[i - 1] + 0.5 * (weights_[i - 1] + weights_[i]) / pieces;
  }
  if (!(cdf_.back() > 0.0) || !std::isfinite(cdf_.back())) throw std::invalid_argument("shutter weights must have a positive sum");
  for (double& value : cdf_) value /= cdf_.back();
}

double ShutterCurve::sample(double u) const {
  const double target = std::clamp(u, 0.0, 1.0);
  const auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end() - 1, target);
  const auto piece = static_cast<std::size_t>(it - cdf_.begin()) - 1;
  const double pieces = static_cast<double>(weights_.size() - 1);
  const double width = 1.0 / pieces;
  const double total = 0.5 * (weights_[piece] + weights_[piece + 1]) * width;  // unnormalised mass of the piece
  const double scale = (cdf_[piece + 1] - cdf_[piece]) / (total > 0.0 ? total : 1.0);
  // Within the piece the density is a + b x (x in [0, width], unnormalised);
  // its integral a x + b x^2 / 2 must equal the remaining mass m.
  const double a = weights_[piece];
  const double b = (weights_[piece + 1] - weights_[piece]) / width;
  const double m = scale > 0.0 ? (target - cdf_[piece]) / scale : 0.0;
  double x;
  if (std::abs(b) < 1e-12 * std::max(1.0, a)) {
    x = a > 0.0 ? m / a : 0.5 * width;
  } else {
    // x = 2m / (a + sqrt(a^2 + 2bm)): the stable root for either sign of b.
    const double root = std::sqrt(std::max(0.0, a * a + 2.0 * b * m));
    x = a + root > 0.0 ? 2.0 * m / (a + root) : 0.0;
  }
  return std::clamp((static_cast<double>(piece) + std::clamp(x / width, 0.0, 1.0)) / pieces, 0.0, 1.0);
}

bool ShutterCurve::is_box() const {
  return std::all_of(weights_.begin(), weights_.end(), [&](double w) { return w == weights_.front(); });
}

std::string ShutterCurve::name() const {
  if (is_box()) return "box";
  if (weights_ == std::vector<double>{0.0, 1.0, 0.0}) return "triangle";
  std::string text;
  for (const double w : weights_) {
    if (!text.empty()) text += ',';  // appended piece by piece: GCC 12 warns (-Wrestrict) on "," + string
    text += format_double(w);
  }
  return text;
}

std::optional<ShutterCurve> parse_shutter_curve(std::string_view text, std::string& problem) {
  if (text == "box") return ShutterCurve({1.0, 1.0});
  if (text == "triangle") return ShutterCurve({0.0, 1.0, 0.0});
  std::vector<double> weights;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string piece(text.substr(begin, comma - begin));
    std::size_t used = 0;
    double weight = 0.0;
    try {
      weight = std::stod(piece, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (piece.empty() || used != piece.size() || !std::isfinite(weight) || weight < 0.0) {
      problem = "'" + piece + "' is not a weight >= 0 (expected box, triangle or weights such as 0,1,1,0)";
      return std::nullopt;
    }
    weights.push_back(weight);
    begin = comma + 1;
  }
  if (weights.size() < 2 || weights.size() > 256) {
    problem = "needs 2 to 256 weights, got " + std::to_string(weights.size());
    return std::nullopt;
  }
  double sum = 0.0;
  for (const double w : weights) sum += w;
  if (!(sum > 0.0)) {
    problem = "the weights must not all be zero";
    return std::nullopt;
  }
  return ShutterCurve(std::move(weights));
}

double ShutterSettings::window_start() const {
  switch (position) {
    case ShutterPosition::start: return 0.0;
    case ShutterPosition::center: return -0.5 * window();
    case ShutterPosition::end: return -window();
  }
  return 0.0;
}

double ShutterSettings::window_fraction(double u, double row) const {
  const double span = window();
  if (!(span > 0.0)) return 0.0;
  return std::clamp((rolling * std::clamp(row, 0.0, 1.0) + open * curve.sample(u)) / span, 0.0, 1.0);
}

std::string describe_shutter(const ShutterSettings& shutter) {
  if (!shutter.active()) return {};
  KeyValueText text;
  text.add("shutter", format_double(shutter.open)).add("shutter_position", std::string(to_string(shutter.position)));
  if (shutter.open > 0.0) text.add("shutter_curve", shutter.curve.name());
  if (shutter.rolling > 0.0) text.add("rolling_shutter", format_double(shutter.rolling));
  return text.str();
}

}  // namespace camanim
