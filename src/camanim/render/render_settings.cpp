#include "camanim/render/render_settings.hpp"

namespace camanim {

std::string_view to_string(Integrator integrator) {
  for (const IntegratorInfo& info : kIntegrators)
    if (info.value == integrator) return info.name;
  return "?";
}

std::optional<Integrator> parse_integrator(std::string_view name) {
  for (const IntegratorInfo& info : kIntegrators)
    if (info.name == name) return info.value;
  return std::nullopt;
}

int default_spp(Integrator integrator) {
  for (const IntegratorInfo& info : kIntegrators)
    if (info.value == integrator) return info.default_spp;
  return 1;
}

}  // namespace camanim
