// A small deterministic generator for tests (no <random> distributions: they
// differ between standard libraries, and references must not).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace camanim::testing {

struct Lcg {
  std::uint64_t state;
  double next() {  // uniform in [0, 1)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  }
  double gaussian() {  // Box-Muller
    const double u = std::max(next(), 1e-300), v = next();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }
};

}  // namespace camanim::testing
