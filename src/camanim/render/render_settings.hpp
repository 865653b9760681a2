// What to render and how: integrator, samples, lighting. Filled by the CLI,
// read by the renderer; names tables feed both the parser and --help.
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

// The light arriving from infinitely far away. Radiance is linear RGB.
struct EnvironmentSettings {
  EnvironmentKind kind = EnvironmentKind::sky;
  glm::vec3 color{1.0f};  // constant colour, or a tint on the sky and the map
  float intensity = 1.0f;
  std::filesystem::path map;     // equirectangular HDR/EXR, +Y up, centre of the image at -Z
  float rotation_degrees = 0.0f;  // about +Y
};

struct RenderSettings {
  Integrator integrator = Integrator::path;
  int width = 1280;
  int height = 720;
  int spp = 0;  // 0 = the integrator's default
  int max_bounces = 4;
  std::uint64_t seed = 0;
  float ao_distance = 0.0f;  // 0 = 10% of the scene's bounding-box diagonal
  // Largest indirect contribution of one path (0 = off). 10 as in Cycles: removes
  // rare fireflies at a small, documented bias.
  float clamp_indirect = 10.0f;
  bool transparent_background = false;  // camera rays that miss contribute nothing (alpha output)
  EnvironmentSettings environment;
  // Add a sun when the scene has no light of its own (punctual or emissive).
  bool default_sun = true;
  glm::vec3 sun_direction{-0.4f, -0.8f, -0.45f};  // the way sunlight travels
  float sun_illuminance = 3.0f;
  bool aov_depth = false;
  bool aov_normal = false;
  bool aov_albedo = false;

  int samples_per_pixel() const { return spp > 0 ? spp : default_spp(integrator); }
};

}  // namespace camanim
