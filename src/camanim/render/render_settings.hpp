// What to render and how: integrator, samples, lighting. Filled by the CLI and
// the regression manifests from the same defaults, read by the renderer; the
// name tables feed the parsers, --help and the fingerprints.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace camanim {

enum class Integrator { preview, path, eyelight, ao };

struct IntegratorInfo {
  Integrator value;
  std::string_view name;
  int default_spp;
  std::string_view help;
};

inline constexpr std::array<IntegratorInfo, 4> kIntegrators{{
    {Integrator::preview, "preview", 4, "direct light with shadows and ambient occlusion: fast looks and overlays"},
    {Integrator::path, "path", 64, "unidirectional path tracing, glTF BRDF, next-event estimation with MIS (default)"},
    {Integrator::eyelight, "eyelight", 1, "primary rays only, shaded |N.V|"},
    {Integrator::ao, "ao", 16, "ambient occlusion"},
}};

std::string_view to_string(Integrator integrator);
std::optional<Integrator> parse_integrator(std::string_view name);
int default_spp(Integrator integrator);

enum class EnvironmentKind { sky, constant, map };

struct EnvironmentKindInfo {
  EnvironmentKind value;
  std::string_view name;  // "map" is never typed: any other --environment value is a file
  std::string_view help;
};

inline constexpr std::array<EnvironmentKindInfo, 3> kEnvironmentKinds{{
    {EnvironmentKind::sky, "sky", "the built-in analytic sky (the default)"},
    {EnvironmentKind::constant, "constant", "one colour from every direction (--environment-color)"},
    {EnvironmentKind::map, "map", "an equirectangular HDR/EXR image"},
}};

std::string_view to_string(EnvironmentKind kind);

// The light arriving from infinitely far away. Radiance is linear RGB.
struct EnvironmentSettings {
  EnvironmentKind kind = EnvironmentKind::sky;
  glm::vec3 color{1.0f};  // constant colour, or a tint on the sky and the map
  float intensity = 1.0f;
  std::filesystem::path map;     // equirectangular HDR/EXR, +Y up, centre of the image at -Z
  float rotation_degrees = 0.0f;  // about +Y
};

// `sky`, `constant`, or any other text as a map file.
EnvironmentSettings environment_from_text(std::string_view text, EnvironmentSettings settings = {});

// Everything that shapes the lights of a RenderScene, which is built once.
struct LightingSettings {
  EnvironmentSettings environment;
  // Add a sun when the scene has no light of its own (punctual or emissive).
  bool default_sun = true;
  glm::vec3 sun_direction{-0.4f, -0.8f, -0.45f};  // the way sunlight travels
  float sun_illuminance = 3.0f;
  // The path integrator picks lights by a light tree (importance by power,
  // distance and orientation) rather than emissive triangles by power alone.
  // Off by default: on the colonnade it measured at parity at equal time
  // (docs/performance.md), so it is opt-in until it wins.
  bool light_tree = false;
};

// Adaptive sampling as in Cycles: each pixel takes samples in doubling rounds
// and stops once its estimated relative error is below the threshold.
struct AdaptiveSettings {
  bool enabled = false;
  double noise_threshold = 0.01;  // relative standard error at which a pixel stops
  int min_spp = 0;                // samples every pixel takes first; 0 = automatic
  // Seconds per frame after which no further round starts; 0 = none. The only
  // setting that makes pixels depend on the machine's speed.
  double time_limit = 0.0;
};

struct RenderSettings {
  Integrator integrator = Integrator::path;
  int spp = 0;  // 0 = the integrator's default; the most a pixel takes under adaptive sampling
  int max_bounces = 4;
  std::uint64_t seed = 0;
  float ao_distance = 0.0f;  // 0 = 10% of the scene's bounding-box diagonal
  // Largest indirect contribution of one path (0 = off). 10 as in Cycles: removes
  // rare fireflies at a small, documented bias.
  float clamp_indirect = 10.0f;
  bool transparent_background = false;  // camera rays that miss contribute nothing (alpha output)
  LightingSettings lighting;
  AdaptiveSettings adaptive;
  bool aov_depth = false;
  bool aov_normal = false;
  bool aov_albedo = false;
  bool aov_variance = false;  // fixed sampling with spp >= 2 only (renderer.cpp)
  // Diffuse and specular radiance and their half-sample means (RadianceResult::specular):
  // fixed sampling with the path and ao integrators only (renderer.cpp).
  bool aov_specular = false;

  int samples_per_pixel() const { return spp > 0 ? spp : default_spp(integrator); }
  // Adaptive sampling applies to the integrators whose noise it can judge (path, ao).
  bool adaptive_sampling() const { return adaptive.enabled && (integrator == Integrator::path || integrator == Integrator::ao); }
};

// The first round's samples: min_spp, or the power of two at or above the
// square root of the maximum (at least 4, at most the maximum).
int adaptive_min_spp(const RenderSettings& settings);

// The lighting as one line of "key=value" text: equal text, equal lights.
std::string describe_lighting(const LightingSettings& lighting);

// The day the renderer's pixels last changed on purpose (".3": the third change that day). Frame fingerprints
// carry it, so `--skip-existing` re-renders frames an older renderer made; bump it
// in the commit that rewrites the regression references.
inline constexpr const char* kPixelRevision = "2026-12-24.3";

// The settings that change the pixels of `settings.integrator`, as one line of
// "key=value" text (part of every frame's fingerprint and header): options an
// integrator never reads, such as --max-bounces for preview, are left out.
std::string describe_render_settings(const RenderSettings& settings);

}  // namespace camanim
