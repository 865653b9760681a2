#include "camanim/anim/bezier.hpp"

#include <cmath>

namespace camanim {

double binomial(int n, int i) {
  assert(n >= 0 && i >= 0 && i <= n);
  double result = 1.0;
  for (int k = 1; k <= i; ++k) result = result * (n - i + k) / k;
  return result;
}

double bernstein(int degree, int i, double u) {
  if (i < 0 || i > degree) return 0.0;
  return binomial(degree, i) * std::pow(u, i) * std::pow(1.0 - u, degree - i);
}

}  // namespace camanim
