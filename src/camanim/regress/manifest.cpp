#include "camanim/regress/manifest.hpp"

#include <array>
#include <set>
#include <string_view>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/json_fields.hpp"

namespace camanim {
namespace fs = std::filesystem;

namespace {

constexpr std::array<std::string_view, 3> kTopFields{"description", "defaults", "cases"};
constexpr std::array<std::string_view, 33> kCaseFields{
    "name",        "description", "scene",     "path",         "frames",      "resolution", "integrator", "spp",
    "seed",        "max_bounces", "threads",   "scene_index",  "environment", "environment_intensity",
    "default_sun", "clamp",       "ao_distance", "tone_map",   "exposure",    "thresholds", "diff_scale",
    "reference",   "statistical", "poses", "adaptive", "noise_threshold", "min_spp",
    "shutter",     "shutter_position", "shutter_curve", "rolling_shutter", "animation", "scene_time_offset"};
constexpr std::array<std::string_view, 6> kThresholdFields{"fail", "fail_percent", "hard_fail", "warn", "warn_percent", "min_ssim"};
constexpr std::array<std::string_view, 5> kStatisticalFields{"block", "batches", "alpha", "sigma_floor", "reference_seed"};
constexpr std::array<std::string_view, 4> kPoseFields{"golden", "fps", "position_tolerance", "orientation_tolerance"};

fs::path resolve(const fs::path& base, const std::string& text) {
  const fs::path p(text);
  return p.is_absolute() ? p : (base / p).lexically_normal();
}

CompareThresholds read_thresholds(const JsonObject& parent) {
  CompareThresholds t;
  if (!parent.has("thresholds")) return t;
  const JsonObject r(parent.at("thresholds"), parent.file(), parent.item("thresholds"), kThresholdFields, true);
  t.fail = r.number_or("fail", t.fail, 0.0);
  t.fail_percent = r.number_or("fail_percent", t.fail_percent, 0.0, 100.0);
  t.hard_fail = r.number_or_infinity("hard_fail", t.hard_fail, 0.0);
  t.warn = r.number_or("warn", t.warn, 0.0);
  t.warn_percent = r.number_or("warn_percent", t.warn_percent, 0.0, 100.0);
  if (r.has("min_ssim")) t.min_ssim = r.number_or("min_ssim", 0.0, -1.0, 1.0);
  return t;
}

StatisticalSettings read_statistical(const JsonObject& r, ShotSpec& shot) {
  StatisticalSettings s;
  s.block = r.integer_or("block", s.block, 2, 1024);
  shot.batches = r.integer_or("batches", 4, 2, 1024);
  s.alpha = r.number_or("alpha", s.alpha, 1e-12, 0.5);
  s.sigma_floor = r.number_or("sigma_floor", s.sigma_floor, 0.0);
  if (r.has("reference_seed")) s.reference_seed = r.unsigned_or("reference_seed", 0);
  return s;
}

PoseGolden read_poses(const JsonObject& r, const fs::path& base) {
  PoseGolden g;
  if (!r.has("golden")) r.fail("golden", "is required");
  g.file = resolve(base, r.string("golden"));
  if (r.has("fps")) g.fps = r.number_or("fps", 24.0, 1e-6, 1000.0);
  g.position_tolerance = r.number_or("position_tolerance", g.position_tolerance, 0.0);
  g.orientation_tolerance = r.number_or("orientation_tolerance", g.orientation_tolerance, 0.0, 180.0);
  return g;
}

bool valid_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

// A choice from a name table, or a located error listing the names.
template <class Table, class Parse>
auto read_choice(const JsonObject& r, std::string_view field, const Table& table, Parse parse, auto fallback) {
  const std::string name = r.string_or(field, std::string(to_string(fallback)));
  const auto value = parse(name);
  if (!value) {
    std::string names;
    for (const auto& info : table) names += (names.empty() ? "" : ", ") + std::string(info.name);
    r.fail(field, "unknown '" + name + "' (expected " + names + ")");
  }
  return *value;
}

// Every rendering field falls back to ShotSpec's defaults, the ones `camanim render` uses.
void read_shot(const JsonObject& r, const fs::path& base, ShotSpec& shot) {
  const ShotSpec defaults;
  RenderSettings& settings = shot.settings;
  shot.frames = r.string_or("frames", defaults.frames);
  shot.frames_source = r.file() + ": " + r.item("frames");
  if (r.has("resolution")) {
    const auto [width, height] = r.image_size("resolution", 16384);
    shot.width = width;
    shot.height = height;
  }
  shot.resolution_source = r.file() + ": " + r.item("resolution");
  settings.integrator = read_choice(r, "integrator", kIntegrators, parse_integrator, defaults.settings.integrator);
  settings.spp = r.integer_or("spp", defaults.settings.spp, 0, 1 << 20);
  settings.seed = r.unsigned_or("seed", defaults.settings.seed);
  settings.max_bounces = r.integer_or("max_bounces", defaults.settings.max_bounces, 0, 1024);
  settings.clamp_indirect = static_cast<float>(r.number_or("clamp", defaults.settings.clamp_indirect, 0.0));
  settings.ao_distance = static_cast<float>(r.number_or("ao_distance", defaults.settings.ao_distance, 0.0));
  settings.adaptive.enabled = r.boolean_or("adaptive", defaults.settings.adaptive.enabled);
  shot.adaptive_source = r.file() + ": " + r.item("adaptive");
  settings.adaptive.noise_threshold = r.number_or("noise_threshold", defaults.settings.adaptive.noise_threshold, 1e-6, 1.0);
  settings.adaptive.min_spp = r.integer_or("min_spp", defaults.settings.adaptive.min_spp, 0, 1 << 20);
  shot.shutter.open = r.number_or("shutter", defaults.shutter.open, 0.0, 1.0);
  shot.shutter.position = read_choice(r, "shutter_position", kShutterPositions, parse_shutter_position, defaults.shutter.position);
  if (r.has("shutter_curve")) {
    std::string problem;
    const std::optional<ShutterCurve> curve = parse_shutter_curve(r.string("shutter_curve"), problem);
    if (!curve) r.fail("shutter_curve", problem);
    shot.shutter.curve = *curve;
  }
  shot.shutter.rolling = r.number_or("rolling_shutter", defaults.shutter.rolling, 0.0, 1.0);
  shot.animation = r.string_or("animation", defaults.animation);
  shot.animation_source = r.file() + ": " + r.item("animation");
  shot.scene_time_offset = r.number_or("scene_time_offset", defaults.scene_time_offset, -1e9, 1e9);
  shot.threads = r.integer_or("threads", defaults.threads, 0, 4096);
  shot.scene_index = r.integer_or("scene_index", defaults.scene_index, -1, 1 << 20);
  LightingSettings& lighting = settings.lighting;
  if (r.has("environment")) {
    lighting.environment = environment_from_text(r.string("environment"), lighting.environment);
    if (lighting.environment.kind == EnvironmentKind::map)
      lighting.environment.map = resolve(base, lighting.environment.map.string());
  }
  lighting.environment.intensity =
      static_cast<float>(r.number_or("environment_intensity", defaults.settings.lighting.environment.intensity, 0.0));
  lighting.default_sun = r.boolean_or("default_sun", defaults.settings.lighting.default_sun);
  shot.output.tone_map = read_choice(r, "tone_map", kToneMaps, parse_tone_map, defaults.output.tone_map);
  shot.output.exposure_ev = r.number_or("exposure", defaults.output.exposure_ev, -64.0, 64.0);
  shot.output.bits = 8;
  shot.output.write_alpha = false;
}

RegressCase read_case(const Json& object, const std::string& file, const std::string& item, const fs::path& base) {
  const JsonObject r(object, file, item, kCaseFields, true);
  RegressCase c;
  c.name = r.string_or("name", "");
  if (!valid_name(c.name)) r.fail("name", "must be a non-empty name of letters, digits, '_', '-' or '.', got '" + c.name + "'");
  if (!r.has("path")) r.fail("path", "is required");
  c.shot.path_file = resolve(base, r.string("path"));
  if (r.has("scene")) c.shot.scene_file = resolve(base, r.string("scene"));
  if (r.has("poses"))
    c.poses = read_poses(JsonObject(r.at("poses"), file, r.item("poses"), kPoseFields, true), base);
  if (!c.renders() && !c.poses) r.fail("", "needs a 'scene' to render or 'poses' to check");
  read_shot(r, base, c.shot);
  c.thresholds = read_thresholds(r);
  c.diff_scale = static_cast<float>(r.number_or("diff_scale", 16.0, 0.0));
  c.reference = resolve(base, r.string_or("reference", c.name));
  if (r.has("statistical"))
    c.statistical = read_statistical(JsonObject(r.at("statistical"), file, r.item("statistical"), kStatisticalFields, true), c.shot);
  if (c.statistical && c.shot.settings.samples_per_pixel() < c.shot.batches)
    r.fail("statistical.batches", "needs at least one sample per batch: spp " + std::to_string(c.shot.settings.samples_per_pixel()) +
                                      " < batches " + std::to_string(c.shot.batches));
  return c;
}

}  // namespace

Manifest load_manifest(const fs::path& file) { return parse_manifest_text(read_input_file(file, "manifest"), file); }

Manifest parse_manifest_text(std::string_view text, const fs::path& file) {
  const std::string name = file.string();
  const Json root = parse_json_text(text, name);
  const JsonObject top(root, name, "", kTopFields, true);
  Manifest manifest;
  manifest.file = file;
  manifest.description = top.string_or("description", "");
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

std::string reference_frame_stem(int frame) {
  std::string digits = std::to_string(frame);
  if (digits.size() < 4) digits.insert(0, 4 - digits.size(), '0');
  return "frame_" + digits;
}

fs::path reference_frame_path(const RegressCase& regress_case, int frame) {
  return regress_case.reference / (reference_frame_stem(frame) + ".png");
}

fs::path reference_blocks_path(const RegressCase& regress_case, int frame) {
  return regress_case.reference / (reference_frame_stem(frame) + ".blocks.json");
}

}  // namespace camanim
