#include "camanim/render/render_settings.hpp"

#include <algorithm>

#include "camanim/base/name_table.hpp"
#include "camanim/base/text.hpp"

namespace camanim {

std::string_view to_string(Integrator integrator) { return name_in(kIntegrators, integrator); }

std::optional<Integrator> parse_integrator(std::string_view name) { return value_in(kIntegrators, name); }

int default_spp(Integrator integrator) {
  for (const IntegratorInfo& info : kIntegrators)
    if (info.value == integrator) return info.default_spp;
  return 1;
}

int adaptive_min_spp(const RenderSettings& settings) {
  const int most = settings.samples_per_pixel();
  if (settings.adaptive.min_spp > 0) return std::min(settings.adaptive.min_spp, most);
  int first = 4;
  while (first * first < most) first *= 2;
  return std::min(first, most);
}

std::string_view to_string(EnvironmentKind kind) { return name_in(kEnvironmentKinds, kind); }

EnvironmentSettings environment_from_text(std::string_view text, EnvironmentSettings settings) {
  const auto kind = value_in(kEnvironmentKinds, text);
  if (kind && *kind != EnvironmentKind::map) {
    settings.kind = *kind;
    settings.map.clear();
  } else {
    settings.kind = EnvironmentKind::map;
    settings.map = std::filesystem::path(text);
  }
  return settings;
}

namespace {

std::string format_vec3(const glm::vec3& v) {
  return format_double(v.x) + "," + format_double(v.y) + "," + format_double(v.z);
}

}  // namespace

std::string describe_lighting(const LightingSettings& lighting) {
  const EnvironmentSettings& environment = lighting.environment;
  KeyValueText text;
  // The map's contents are fingerprinted separately; its name is for people.
  std::string kind(to_string(environment.kind));
  if (environment.kind == EnvironmentKind::map) {
    kind += ':';  // appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on ":" + string
    kind += environment.map.filename().string();
  }
  text.add("environment", kind)
      .add("environment_color", format_vec3(environment.color))
      .add("environment_intensity", format_double(environment.intensity))
      .add("environment_rotation", format_double(environment.rotation_degrees))
      .add("default_sun", lighting.default_sun ? "on" : "off");
  if (lighting.default_sun)
    text.add("sun_direction", format_vec3(lighting.sun_direction)).add("sun_illuminance", format_double(lighting.sun_illuminance));
  if (lighting.light_tree) text.add("light_tree", "on");  // named only when on: the default's text predates it
  return text.str();
}

std::string describe_render_settings(const RenderSettings& settings) {
  const Integrator integrator = settings.integrator;
  KeyValueText text;
  text.add("integrator", to_string(integrator))
      .add("spp", std::to_string(settings.samples_per_pixel()))
      .add("seed", std::to_string(settings.seed));
  if (settings.adaptive_sampling()) {
    text.add("adaptive", "on")
        .add("noise_threshold", format_double(settings.adaptive.noise_threshold))
        .add("min_spp", std::to_string(adaptive_min_spp(settings)));
    if (settings.adaptive.time_limit > 0.0) text.add("time_limit", format_double(settings.adaptive.time_limit));
  }
  if (integrator == Integrator::path)
    text.add("max_bounces", std::to_string(settings.max_bounces)).add("clamp", format_double(settings.clamp_indirect));
  if (integrator == Integrator::preview || integrator == Integrator::ao) text.add("ao_distance", format_double(settings.ao_distance));
  // Eyelight shades |N.V| and ao sees a white sky: neither reads the lights.
  if (integrator == Integrator::path || integrator == Integrator::preview) text.append(describe_lighting(settings.lighting));
  text.add("background", settings.transparent_background ? "transparent" : "environment");
  std::string aovs;
  for (const auto& [on, name] : {std::pair{settings.aov_depth, "depth"}, {settings.aov_normal, "normal"}, {settings.aov_albedo, "albedo"},
                                 {settings.aov_variance, "variance"}, {settings.aov_specular, "specular"}})
    if (on) aovs.append(aovs.empty() ? "" : ",").append(name);
  return text.add("aov", aovs.empty() ? "none" : aovs).str();
}

}  // namespace camanim
