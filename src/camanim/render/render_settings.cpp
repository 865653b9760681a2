#include "camanim/render/render_settings.hpp"

#include "camanim/base/name_table.hpp"

namespace camanim {

std::string_view to_string(Integrator integrator) { return name_in(kIntegrators, integrator); }

std::optional<Integrator> parse_integrator(std::string_view name) { return value_in(kIntegrators, name); }

int default_spp(Integrator integrator) {
  for (const IntegratorInfo& info : kIntegrators)
    if (info.value == integrator) return info.default_spp;
  return 1;
}

}  // namespace camanim
