#include "camanim/regress/manifest.hpp"

#include <array>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"

namespace camanim {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr std::array<std::string_view, 3> kTopFields{"description", "defaults", "cases"};
constexpr std::array<std::string_view, 23> kCaseFields{
    "name",        "description", "scene",     "path",         "frames",      "resolution", "integrator", "spp",
    "seed",        "max_bounces", "threads",   "scene_index",  "environment", "environment_intensity",
    "default_sun", "clamp",       "ao_distance", "tone_map",   "exposure",    "thresholds", "diff_scale",
    "reference",   "statistical"};
constexpr std::array<std::string_view, 6> kThresholdFields{"fail", "fail_percent", "hard_fail", "warn", "warn_percent", "min_ssim"};
constexpr std::array<std::string_view, 5> kStatisticalFields{"block", "batches", "alpha", "sigma_floor", "reference_seed"};
constexpr std::array<std::string_view, 4> kPoseFields{"golden", "fps", "position_tolerance", "orientation_tolerance"};

// Reads fields of one object, reporting "file: item.field: problem".
class Reader {
 public:
  Reader(const Json& object, std::string file, std::string item) : object_(object), file_(std::move(file)), item_(std::move(item)) {
    if (!object_.is_object()) fail("", "must be an object");
  }

  template <std::size_t N>
  void check_fields(const std::array<std::string_view, N>& known, std::initializer_list<std::string_view> extra = {}) const {
    for (const auto& [key, value] : object_.items()) {
      bool found = key.rfind("$", 0) == 0;
      for (std::string_view name : known) found = found || name == key;
      for (std::string_view name : extra) found = found || name == key;
      if (found) continue;
      std::vector<std::string_view> candidates(known.begin(), known.end());
      candidates.insert(candidates.end(), extra.begin(), extra.end());
      const std::string suggestion = closest_match(key, candidates);
      fail("", "unknown field '" + key + "'" + (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
    }
  }

  bool has(const char* field) const { return object_.contains(field) && !object_.at(field).is_null(); }
  const Json& at(const char* field) const { return object_.at(field); }

  double number(const char* field, double fallback, double low = -1e300, double high = 1e300) const {
    if (!has(field)) return fallback;
    const Json& value = at(field);
    if (value.is_string() && value.get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
    if (!value.is_number()) fail(field, "must be a number");
    const double x = value.get<double>();
    if (!(x >= low && x <= high)) fail(field, "must be in [" + format_double(low) + ", " + format_double(high) + "], got " + format_double(x));
    return x;
  }

  int integer(const char* field, int fallback, int low, int high) const {
    if (!has(field)) return fallback;
    const Json& value = at(field);
    if (!value.is_number_integer()) fail(field, "must be an integer");
    const long long x = value.get<long long>();
    if (x < low || x > high) fail(field, "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], got " + std::to_string(x));
    return static_cast<int>(x);
  }

  std::uint64_t unsigned_integer(const char* field, std::uint64_t fallback) const {
    if (!has(field)) return fallback;
    const Json& value = at(field);
    if (!value.is_number_unsigned()) fail(field, "must be a non-negative integer");
    return value.get<std::uint64_t>();
  }

  std::string text(const char* field, const std::string& fallback = "") const {
    if (!has(field)) return fallback;
    if (!at(field).is_string()) fail(field, "must be a string");
    return at(field).get<std::string>();
  }

  bool boolean(const char* field, bool fallback) const {
    if (!has(field)) return fallback;
    if (!at(field).is_boolean()) fail(field, "must be true or false");
    return at(field).get<bool>();
  }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(located_message(file_, field.empty() ? item_ : item_ + "." + field, problem));
  }

  std::string item(const char* field) const { return item_ + "." + field; }
  const std::string& file() const { return file_; }

 private:
  const Json& object_;
  std::string file_;
  std::string item_;
};

fs::path resolve(const fs::path& base, const std::string& text) {
  const fs::path p(text);
  return p.is_absolute() ? p : (base / p).lexically_normal();
}

CompareThresholds read_thresholds(const Reader& parent) {
  CompareThresholds t;
  if (!parent.has("thresholds")) return t;
  const Reader r(parent.at("thresholds"), parent.file(), parent.item("thresholds"));
  r.check_fields(kThresholdFields);
  t.fail = r.number("fail", t.fail, 0.0);
  t.fail_percent = r.number("fail_percent", t.fail_percent, 0.0, 100.0);
  t.hard_fail = r.number("hard_fail", t.hard_fail, 0.0);
  t.warn = r.number("warn", t.warn, 0.0);
  t.warn_percent = r.number("warn_percent", t.warn_percent, 0.0, 100.0);
  if (r.has("min_ssim")) t.min_ssim = r.number("min_ssim", 0.0, -1.0, 1.0);
  return t;
}

StatisticalSettings read_statistical(const Reader& parent) {
  const Reader r(parent.at("statistical"), parent.file(), parent.item("statistical"));
  r.check_fields(kStatisticalFields);
  StatisticalSettings s;
  s.block = r.integer("block", s.block, 2, 1024);
  s.batches = r.integer("batches", s.batches, 2, 1024);
  s.alpha = r.number("alpha", s.alpha, 1e-12, 0.5);
  s.sigma_floor = r.number("sigma_floor", s.sigma_floor, 0.0);
  if (r.has("reference_seed")) s.reference_seed = r.unsigned_integer("reference_seed", 0);
  return s;
}

PoseGolden read_poses(const Reader& parent, const fs::path& base) {
  const Reader r(parent.at("poses"), parent.file(), parent.item("poses"));
  r.check_fields(kPoseFields);
  PoseGolden g;
  if (!r.has("golden")) r.fail("golden", "is required");
  g.file = resolve(base, r.text("golden"));
  if (r.has("fps")) g.fps = r.number("fps", 24.0, 1e-6, 1000.0);
  g.position_tolerance = r.number("position_tolerance", g.position_tolerance, 0.0);
  g.orientation_tolerance = r.number("orientation_tolerance", g.orientation_tolerance, 0.0, 180.0);
  return g;
}

bool valid_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

RegressCase read_case(const Json& object, const std::string& file, const std::string& item, const fs::path& base) {
  const Reader r(object, file, item);
  r.check_fields(kCaseFields, {"poses"});
  RegressCase c;
  c.name = r.text("name");
  if (!valid_name(c.name)) r.fail("name", "must be a non-empty name of letters, digits, '_', '-' or '.', got '" + c.name + "'");
  if (!r.has("path")) r.fail("path", "is required");
  c.path = resolve(base, r.text("path"));
  if (r.has("scene")) c.scene = resolve(base, r.text("scene"));
  if (r.has("poses")) c.poses = read_poses(r, base);
  if (!c.renders() && !c.poses) r.fail("", "needs a 'scene' to render or 'poses' to check");
  c.frames = r.text("frames");
  if (r.has("resolution")) {
    const Json& value = r.at("resolution");
    if (!value.is_array() || value.size() != 2 || !value[0].is_number_integer() || !value[1].is_number_integer() ||
        value[0].get<int>() < 1 || value[1].get<int>() < 1 || value[0].get<int>() > 16384 || value[1].get<int>() > 16384)
      r.fail("resolution", "must be [width, height] in pixels, 1 to 16384");
    c.width = value[0].get<int>();
    c.height = value[1].get<int>();
  }
  const std::string integrator = r.text("integrator", "path");
  const auto parsed = parse_integrator(integrator);
  if (!parsed) r.fail("integrator", "unknown '" + integrator + "' (expected preview, path, eyelight or ao)");
  c.settings.integrator = *parsed;
  c.settings.spp = r.integer("spp", 0, 0, 1 << 20);
  c.settings.seed = r.unsigned_integer("seed", 0);
  c.settings.max_bounces = r.integer("max_bounces", c.settings.max_bounces, 0, 1024);
  c.threads = r.integer("threads", 0, 0, 4096);
  c.scene_index = r.integer("scene_index", -1, -1, 1 << 20);
  const std::string environment = r.text("environment", "sky");
  if (environment == "sky") {
    c.settings.environment.kind = EnvironmentKind::sky;
  } else if (environment == "constant") {
    c.settings.environment.kind = EnvironmentKind::constant;
  } else {
    c.settings.environment.kind = EnvironmentKind::map;
    c.settings.environment.map = resolve(base, environment);
  }
  c.settings.environment.intensity = static_cast<float>(r.number("environment_intensity", 1.0, 0.0));
  c.settings.default_sun = r.boolean("default_sun", true);
  c.settings.clamp_indirect = static_cast<float>(r.number("clamp", 0.0, 0.0));
  c.settings.ao_distance = static_cast<float>(r.number("ao_distance", 0.0, 0.0));
  const std::string tone_map = r.text("tone_map", "aces");
  const auto parsed_tone_map = parse_tone_map(tone_map);
  if (!parsed_tone_map) r.fail("tone_map", "unknown '" + tone_map + "' (expected none, aces or reinhard)");
  c.output.tone_map = *parsed_tone_map;
  c.output.exposure_ev = r.number("exposure", 0.0, -64.0, 64.0);
  c.output.bits = 8;
  c.output.write_alpha = false;
  c.thresholds = read_thresholds(r);
  c.diff_scale = static_cast<float>(r.number("diff_scale", 16.0, 0.0));
  c.reference = resolve(base, r.text("reference", c.name));
  if (r.has("statistical")) c.statistical = read_statistical(r);
  if (c.statistical && c.settings.samples_per_pixel() < c.statistical->batches)
    r.fail("statistical.batches", "needs at least one sample per batch: spp " + std::to_string(c.settings.samples_per_pixel()) +
                                      " < batches " + std::to_string(c.statistical->batches));
  return c;
}

}  // namespace

Manifest load_manifest(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(located_message(file.string(), "", "cannot open manifest"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  Json root;
  try {
    root = Json::parse(buffer.str());
  } catch (const Json::parse_error& e) {
    throw InputError(located_message(file.string(), "", std::string("invalid JSON: ") + e.what()));
  }
  const std::string name = file.string();
  const Reader top(root, name, "");
  top.check_fields(kTopFields);
  Manifest manifest;
  manifest.file = file;
  manifest.description = top.text("description");
  if (!top.has("cases") || !root.at("cases").is_array() || root.at("cases").empty())
    throw InputError(located_message(name, "cases", "must be a non-empty array"));
  Json defaults = Json::object();
  if (top.has("defaults")) {
    defaults = root.at("defaults");
    if (!defaults.is_object()) throw InputError(located_message(name, "defaults", "must be an object"));
    if (defaults.contains("name")) throw InputError(located_message(name, "defaults.name", "a name cannot be a default"));
  }
  const fs::path base = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  std::set<std::string> names;
  const Json& cases = root.at("cases");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string item = "cases[" + std::to_string(i) + "]";
    if (!cases[i].is_object()) throw InputError(located_message(name, item, "must be an object"));
    Json merged = defaults;
    merged.merge_patch(cases[i]);
    RegressCase c = read_case(merged, name, item, base);
    if (!names.insert(c.name).second) throw InputError(located_message(name, item + ".name", "duplicate case name '" + c.name + "'"));
    manifest.cases.push_back(std::move(c));
  }
  return manifest;
}

namespace {

std::string frame_stem(int frame) {
  std::string digits = std::to_string(frame);
  if (digits.size() < 4) digits.insert(0, 4 - digits.size(), '0');
  return "frame_" + digits;
}

}  // namespace

fs::path reference_frame_path(const RegressCase& regress_case, int frame) {
  return regress_case.reference / (frame_stem(frame) + ".png");
}

fs::path reference_blocks_path(const RegressCase& regress_case, int frame) {
  return regress_case.reference / (frame_stem(frame) + ".blocks.json");
}

}  // namespace camanim
