#include "camanim/denoise/nfor_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace camanim::denoise {

namespace {

constexpr int kDims = 10;  // 1, normal (3), albedo (3), depth, screen x, y
constexpr int kMaxCandidates = 2;
// Ridge on the non-constant terms, relative to the sum of weights: keeps the fit
// solvable in flat windows (constant features) at no visible bias.
constexpr double kRidge = 1e-3;
// exp(-9.2) < 1e-4: taps beyond this distance are left out.
constexpr float kMaxDistance = 9.2f;
// The second pass's guide variance is at least this fraction of a half's
// (chosen by measured error, docs/denoise.md: 0.00823 without, 0.00748 at 0.05,
// 0.00759 at 0.2).
constexpr float kGuideVarianceFloor = 0.05f;
// The tiles whose patch terms are shared (TileDistances).
constexpr int kTileWidth = 32, kTileHeight = 4;

// Four floats, one SSE register: the compiler's vector extension, whose
// arithmetic is lane by lane, so sums come out exactly as in scalar code.
using Float4 = float __attribute__((vector_size(16)));
constexpr std::size_t kChunks = 3;  // the features (kDims) padded with zeros to 3 x 4

// The weighted normal matrix X^T W X of one fit as full rows of the padded
// features; only the upper triangle (j >= i) is computed and read, its entries
// the sums, in tap order, of (w x_i) x_j.
struct NormalMatrix {
  std::array<std::array<Float4, kChunks>, kDims> rows{};
  float at(std::size_t i, std::size_t j) const { return rows[i][j / 4][j % 4]; }
};

// One right-hand side X^T W y of the normal equations (lanes: the colour, 0).
struct NormalRight {
  std::array<Float4, kDims> right{};
  glm::vec3 at(std::size_t i) const { return {right[i][0], right[i][1], right[i][2]}; }
};

// The Cholesky factor of one ridge-regularised normal matrix, in double; shared
// by every right-hand side fitted with the same weights.
struct Factorised {
  std::array<std::array<double, kDims>, kDims> l{};
  double total = 0.0;  // the sum of weights
  bool singular = false;
};

Factorised factorise(const NormalMatrix& system) {
  std::array<std::array<double, kDims>, kDims> a{};
  for (std::size_t i = 0; i < kDims; ++i)
    for (std::size_t j = i; j < kDims; ++j) a[i][j] = a[j][i] = static_cast<double>(system.at(i, j));
  Factorised result;
  result.total = a[0][0];
  const double ridge = kRidge * result.total + 1e-12;
  for (std::size_t i = 1; i < kDims; ++i) a[i][i] += ridge;
  auto& l = result.l;
  for (std::size_t i = 0; i < kDims; ++i)
    for (std::size_t j = 0; j <= i; ++j) {
      double sum = a[i][j];
      for (std::size_t k = 0; k < j; ++k) sum -= l[i][k] * l[j][k];
      if (i == j) {
        if (!(sum > 0.0)) {
          result.singular = true;
          return result;
        }
        l[i][i] = std::sqrt(sum);
      } else {
        l[i][j] = sum / l[j][j];
      }
    }
  return result;
}

// The fit's coefficients beta (the colour is beta . x), or the weighted mean as
// beta_0 (the others 0) when the system is singular.
using Coefficients = std::array<glm::vec3, kDims>;

Coefficients solve(const Factorised& factor, const NormalRight& system) {
  Coefficients result{};
  if (factor.singular) {
    if (factor.total > 0.0) result[0] = system.at(0) / static_cast<float>(factor.total);
    return result;
  }
  const auto& l = factor.l;
  glm::dvec3 z[kDims];
  for (std::size_t i = 0; i < kDims; ++i) {  // L z = b
    glm::dvec3 sum(system.at(i));
    for (std::size_t k = 0; k < i; ++k) sum -= l[i][k] * z[k];
    z[i] = sum / l[i][i];
  }
  glm::dvec3 beta[kDims];
  for (std::size_t i = kDims; i-- > 0;) {  // L^T beta = z
    glm::dvec3 sum = z[i];
    for (std::size_t k = i + 1; k < kDims; ++k) sum -= l[k][i] * beta[k];
    beta[i] = sum / l[i][i];
  }
  for (std::size_t i = 0; i < kDims; ++i) result[i] = glm::vec3(beta[i]);
  return result;
}

// What steers the weights of one fit: a colour per pixel and the variance of its luminance.
struct Guide {
  const std::vector<glm::vec3>* value;
  const std::vector<float>* variance;
};

// The candidates' 1 / k^2: the distance at bandwidth k is the one at k = 1 over k^2.
struct Candidates {
  int count = 1;
  std::array<float, kMaxCandidates> inverse_k2{};
  float smallest_inverse_k2 = 0.0f;  // of the widest candidate
};

Candidates candidates_of(const NforSettings& settings) {
  Candidates result;
  result.inverse_k2[0] = 1.0f / (settings.bandwidth * settings.bandwidth);
  if (settings.wide_bandwidth > 0.0f) {
    result.inverse_k2[1] = 1.0f / (settings.wide_bandwidth * settings.wide_bandwidth);
    result.count = 2;
  }
  result.smallest_inverse_k2 = *std::min_element(result.inverse_k2.begin(), result.inverse_k2.begin() + result.count);
  return result;
}

// One pixel pair's term of d2(p, q) at k = 1 (the header's formula).
inline float patch_term(const glm::vec3& up, const glm::vec3& uq, float vp, float vq) {
  const glm::vec3 d = up - uq;
  return (glm::dot(d, d) - 3.0f * (vp + std::min(vp, vq))) / (1e-10f + vp + vq);
}

float patch_normaliser(int f) { return 3.0f * static_cast<float>((2 * f + 1) * (2 * f + 1)); }

// d2(p, q) at k = 1, patches clamped at the image border.
float patch_distance(const FeatureFrame& frame, const Guide& guide, int x, int y, int qx, int qy, int f) {
  const int width = frame.width, height = frame.height;
  const std::vector<glm::vec3>& u = *guide.value;
  const std::vector<float>& v = *guide.variance;
  float distance = 0.0f;
  for (int oy = -f; oy <= f; ++oy) {
    const int py = std::clamp(y + oy, 0, height - 1) * width, ty = std::clamp(qy + oy, 0, height - 1) * width;
    for (int ox = -f; ox <= f; ++ox) {
      const auto pp = static_cast<std::size_t>(py + std::clamp(x + ox, 0, width - 1));
      const auto qq = static_cast<std::size_t>(ty + std::clamp(qx + ox, 0, width - 1));
      distance += patch_term(u[pp], u[qq], v[pp], v[qq]);
    }
  }
  return distance / patch_normaliser(f);
}

// The window's taps as offsets from p, in scan order: the dense core, and beyond
// it every stride-th row and column, each such tap standing for stride^2 pixels.
struct Tap {
  int dx, dy;
  float weight;
  bool outer;
};

std::vector<Tap> window_taps(const NforSettings& settings) {
  const int r = settings.radius, stride = std::max(1, settings.stride), dense = settings.dense_radius;
  std::vector<Tap> taps;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const bool outer = std::max(std::abs(dx), std::abs(dy)) > dense;
      if (outer && (dx % stride != 0 || dy % stride != 0)) continue;
      taps.push_back({dx, dy, outer ? static_cast<float>(stride * stride) : 1.0f, outer});
    }
  return taps;
}

// A guide as planes (one per colour channel, and the variance), so that the
// patch terms of a row are computed four lanes at a time (SSE2): the same
// operations in the same order as patch_term(), lane by lane, so the same bits.
struct GuidePlanes {
  std::vector<float> x, y, z, v;

  explicit GuidePlanes(const Guide& guide) {
    const std::size_t n = guide.value->size();
    x.resize(n), y.resize(n), z.resize(n), v = *guide.variance;
    for (std::size_t p = 0; p < n; ++p) {
      x[p] = (*guide.value)[p].x, y[p] = (*guide.value)[p].y, z[p] = (*guide.value)[p].z;
    }
  }

  // patch_term(s, s + shift) for `count` consecutive pixels s from `first`.
  void terms(std::size_t first, std::ptrdiff_t shift, std::size_t count, float* out) const {
    const float *px = x.data() + first, *py = y.data() + first, *pz = z.data() + first, *pv = v.data() + first;
    const float *qx = px + shift, *qy = py + shift, *qz = pz + shift, *qv = pv + shift;
    for (std::size_t i = 0; i < count; ++i) {
      const float dx = px[i] - qx[i], dy = py[i] - qy[i], dz = pz[i] - qz[i];
      const float vp = pv[i], vq = qv[i];
      const float smaller = vq < vp ? vq : vp;  // std::min(vp, vq)
      out[i] = ((dx * dx + dy * dy) + dz * dz - 3.0f * (vp + smaller)) / (1e-10f + vp + vq);
    }
  }
};

// A tile of pixels and, per guide and tap, the patch terms of every pixel s of
// the tile grown by the patch radius: term(s, s + tap). The patch distance of a
// pixel whose patches lie inside the image is the sum of nine of them, in the
// order patch_distance() adds them, so it is bit-identical to patch_distance()
// at a ninth of the cost (each term is shared by the nine patches holding it).
struct TileDistances {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the tile [x0, x1) x [y0, y1)
  int f = 1, span = 0, rows = 0;       // the grown tile's width and height
  std::vector<float> terms;            // [guide][tap][row][column]

  void compute(const FeatureFrame& frame, const std::array<GuidePlanes, 2>& guides, int guide_count,
               const std::vector<Tap>& taps) {
    span = x1 - x0 + 2 * f;
    rows = y1 - y0 + 2 * f;
    const std::size_t plane = static_cast<std::size_t>(span * rows);
    terms.resize(plane * taps.size() * static_cast<std::size_t>(guide_count));
    for (int g = 0; g < guide_count; ++g) {
      const GuidePlanes& guide = guides[static_cast<std::size_t>(g)];
      for (std::size_t t = 0; t < taps.size(); ++t) {
        float* out = terms.data() + (static_cast<std::size_t>(g) * taps.size() + t) * plane;
        // Only pairs with both pixels in the image; the others are never read.
        const int sy0 = std::max({y0 - f, 0, -taps[t].dy}), sy1 = std::min({y1 + f, frame.height, frame.height - taps[t].dy});
        const int sx0 = std::max({x0 - f, 0, -taps[t].dx}), sx1 = std::min({x1 + f, frame.width, frame.width - taps[t].dx});
        const std::ptrdiff_t shift = taps[t].dy * frame.width + taps[t].dx;
        for (int sy = sy0; sy < sy1; ++sy) {
          const std::size_t first = static_cast<std::size_t>(sy * frame.width + sx0);
          guide.terms(first, shift, static_cast<std::size_t>(sx1 - sx0),
                      out + static_cast<std::size_t>((sy - (y0 - f)) * span + (sx0 - (x0 - f))));
        }
      }
    }
  }

  // d2(p, p + taps[t]) under guide g; the patches of p and q must lie inside the image.
  float distance(std::size_t g, std::size_t t, std::size_t tap_count, int x, int y) const {
    const float* plane = terms.data() + (g * tap_count + t) * static_cast<std::size_t>(span * rows);
    float sum = 0.0f;
    for (int oy = -f; oy <= f; ++oy) {
      const float* row = plane + static_cast<std::size_t>((y + oy - (y0 - f)) * span + (x - (x0 - f)));
      for (int ox = -f; ox <= f; ++ox) sum += row[ox];
    }
    return sum / patch_normaliser(f);
  }
};

// Per candidate, the fits of the two halves at one pixel.
struct PixelFits {
  std::array<glm::vec3, kMaxCandidates> a{}, b{};
};

constexpr std::size_t kMaxSystems = 2 * kMaxCandidates;

// The taps of one pixel's window that take part in a fit: their features, the
// weight of each system (0 where a system leaves the tap out) and the halves'
// values. Gathered first so that each sum of the normal equations is then
// accumulated in registers over all taps, in tap order.
struct GatheredTaps {
  std::size_t count = 0;
  std::vector<std::array<Float4, kChunks>> features;
  std::array<std::vector<float>, kMaxSystems> weights;
  std::array<std::vector<Float4>, 2> values;
  std::vector<std::size_t> pixel;  // q
  std::vector<bool> reconstructed;  // q lies in the part of the window the fit reconstructs

  void reserve(std::size_t taps) {
    features.resize(taps);
    for (std::vector<float>& w : weights) w.resize(taps);
    for (std::vector<Float4>& v : values) v.resize(taps);
    pixel.resize(taps);
    reconstructed.resize(taps);
  }
};

// Per candidate and half, the sums of the reconstructions a pixel received from
// the fits whose windows hold it: lanes 0-2 the weighted colour, lane 3 the weight.
struct PixelSums {
  std::array<std::array<Float4, kMaxCandidates>, 2> halves{};  // [half][candidate]
};

// Adds the fit `beta` of a window, evaluated at its reconstructed taps, to their
// pixels' sums, each weighted by its regression weight. Skipped when not finite.
void scatter_fit(const GatheredTaps& gathered, const Coefficients& beta, const float* weight,
                 std::size_t half, std::size_t candidate, std::vector<PixelSums>& sums) {
  for (const glm::vec3& b : beta)
    if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.z)) return;
  std::array<Float4, kDims> lanes;
  for (std::size_t i = 0; i < kDims; ++i) lanes[i] = Float4{beta[i].x, beta[i].y, beta[i].z, 0.0f};
  lanes[0][3] = 1.0f;  // x_0 = 1: lane 3 sums the weights
  for (std::size_t t = 0; t < gathered.count; ++t) {
    if (!gathered.reconstructed[t] || weight[t] == 0.0f) continue;
    const std::array<Float4, kChunks>& x = gathered.features[t];
    Float4 value = lanes[0];
    for (std::size_t i = 1; i < kDims; ++i) value += x[i / 4][i % 4] * lanes[i];
    sums[gathered.pixel[t]].halves[half][candidate] += weight[t] * value;
  }
}

// Row i of the normal matrix of the system with weights `weight`, from chunk
// First on (the upper triangle), and its right-hand sides for `Halves` halves
// from first_half on; the sums are kept in registers over the taps.
template <std::size_t First, std::size_t Halves>
void accumulate_row(const GatheredTaps& gathered, const float* weight, std::size_t i, std::size_t first_half,
                    NormalMatrix& matrix, std::array<NormalRight, 2>& rights) {
  Float4 sum0{}, sum1{}, sum2{}, right0{}, right1{};
  const Float4* values0 = gathered.values[first_half].data();
  const Float4* values1 = gathered.values[Halves > 1 ? first_half + 1 : first_half].data();
  for (std::size_t t = 0; t < gathered.count; ++t) {
    const std::array<Float4, kChunks>& x = gathered.features[t];
    const float wi = weight[t] * x[i / 4][i % 4];
    if constexpr (First == 0) sum0 += wi * x[0];
    if constexpr (First <= 1) sum1 += wi * x[1];
    sum2 += wi * x[2];
    right0 += wi * values0[t];
    if constexpr (Halves > 1) right1 += wi * values1[t];
  }
  if constexpr (First == 0) matrix.rows[i][0] = sum0;
  if constexpr (First <= 1) matrix.rows[i][1] = sum1;
  matrix.rows[i][2] = sum2;
  rights[first_half].right[i] = right0;
  if constexpr (Halves > 1) rights[first_half + 1].right[i] = right1;
}

// The normal matrix of `system` and its right-hand sides for `halves` (1 or 2) halves from first_half on.
template <std::size_t Halves>
void accumulate_system(const GatheredTaps& gathered, std::size_t system, std::size_t first_half, NormalMatrix& matrix,
                       std::array<NormalRight, 2>& rights) {
  const float* weight = gathered.weights[system].data();
  for (std::size_t i = 0; i < 4; ++i) accumulate_row<0, Halves>(gathered, weight, i, first_half, matrix, rights);
  for (std::size_t i = 4; i < 8; ++i) accumulate_row<1, Halves>(gathered, weight, i, first_half, matrix, rights);
  for (std::size_t i = 8; i < kDims; ++i) accumulate_row<2, Halves>(gathered, weight, i, first_half, matrix, rights);
}

// The fits at (x, y) of both halves of `signal`, half a weighted by guides[0] and
// half b by guides[1] (the same guide when `shared`: then both halves share the
// normal matrix and its factorisation), for every candidate bandwidth: returns
// their values at (x, y) and, with `sums`, adds their reconstructions of the
// pixels within `reach` to those pixels' sums. The patch distances come from
// `tile` where it holds them (it may be null).
PixelFits fit_pixel(const FeatureFrame& frame, const HalfSignal& signal, const std::array<Guide, 2>& guides, bool shared,
                    const Candidates& candidates, const std::vector<Tap>& taps, const TileDistances* tile,
                    GatheredTaps& gathered, int x, int y, const NforSettings& settings, int reach,
                    std::vector<PixelSums>* sums) {
  const int width = frame.width, height = frame.height;
  const int r = settings.radius, f = settings.patch_radius;
  const auto p = static_cast<std::size_t>(y * width + x);
  const bool surface = frame.surface(p);
  const float inverse_span = 1.0f / static_cast<float>(r + 1);
  const std::size_t count = static_cast<std::size_t>(candidates.count);
  // System half * count + c: the fit of `half` (both halves when shared) at candidate c.
  const std::size_t weighted_halves = shared ? 1 : 2;
  const bool p_inside = tile != nullptr && x >= f && y >= f && x < width - f && y < height - f;
  gathered.count = 0;
  for (std::size_t t = 0; t < taps.size(); ++t) {
    const int qx = x + taps[t].dx, qy = y + taps[t].dy;
    if (qx < 0 || qy < 0 || qx >= width || qy >= height) continue;
    const auto q = static_cast<std::size_t>(qy * width + qx);
    if (frame.surface(q) != surface) continue;
    std::array<float, 2> distance{0.0f, 0.0f};
    if (q != p) {
      const bool from_tile = p_inside && qx >= f && qy >= f && qx < width - f && qy < height - f;
      const auto measure = [&](std::size_t g) {
        return from_tile ? tile->distance(g, t, taps.size(), x, y) : patch_distance(frame, guides[g], x, y, qx, qy, f);
      };
      distance[0] = measure(0);
      distance[1] = shared ? distance[0] : measure(1);
      if (std::min(distance[0], distance[1]) * candidates.smallest_inverse_k2 > kMaxDistance) continue;
    }
    const std::size_t g = gathered.count++;
    gathered.pixel[g] = q;
    gathered.reconstructed[g] = std::max(std::abs(taps[t].dx), std::abs(taps[t].dy)) <= reach;
    std::array<Float4, kChunks>& features = gathered.features[g];
    features = {};
    features[0][0] = 1.0f;
    if (surface) {
      const glm::vec3 dn = frame.normal[q] - frame.normal[p], da = frame.albedo[q] - frame.albedo[p];
      for (std::size_t c = 0; c < 3; ++c) {
        features[(1 + c) / 4][(1 + c) % 4] = dn[static_cast<int>(c)];
        features[(4 + c) / 4][(4 + c) % 4] = da[static_cast<int>(c)];
      }
      features[1][3] = std::clamp((frame.depth[q] - frame.depth[p]) / frame.depth[p], -1.0f, 1.0f);
    }
    features[2][0] = static_cast<float>(qx - x) * inverse_span;
    features[2][1] = static_cast<float>(qy - y) * inverse_span;
    gathered.values[0][g] = Float4{signal.a[q].x, signal.a[q].y, signal.a[q].z, 0.0f};
    gathered.values[1][g] = Float4{signal.b[q].x, signal.b[q].y, signal.b[q].z, 0.0f};
    for (std::size_t half = 0; half < weighted_halves; ++half)
      for (std::size_t c = 0; c < count; ++c) {
        const float scaled = std::max(0.0f, distance[half] * candidates.inverse_k2[c]);
        gathered.weights[half * count + c][g] = scaled > kMaxDistance ? 0.0f : std::exp(-scaled) * taps[t].weight;
      }
  }
  PixelFits fits;
  const auto clean = [](const glm::vec3& fit, const glm::vec3& fallback) {
    const bool finite = std::isfinite(fit.x) && std::isfinite(fit.y) && std::isfinite(fit.z);
    return finite ? glm::max(fit, glm::vec3(0.0f)) : fallback;
  };
  for (std::size_t c = 0; c < count; ++c) {
    std::array<NormalRight, 2> rights;  // of half a and b
    NormalMatrix matrix_a;
    if (shared)
      accumulate_system<2>(gathered, c, 0, matrix_a, rights);
    else
      accumulate_system<1>(gathered, c, 0, matrix_a, rights);
    const Factorised factor_a = factorise(matrix_a);
    const Coefficients beta_a = solve(factor_a, rights[0]);
    Coefficients beta_b;
    std::size_t system_b = c;
    if (shared) {
      beta_b = solve(factor_a, rights[1]);
    } else {
      system_b = count + c;
      NormalMatrix matrix_b;
      accumulate_system<1>(gathered, system_b, 1, matrix_b, rights);
      beta_b = solve(factorise(matrix_b), rights[1]);
    }
    fits.a[c] = clean(beta_a[0], signal.a[p]);
    fits.b[c] = clean(beta_b[0], signal.b[p]);
    if (sums) {
      scatter_fit(gathered, beta_a, gathered.weights[c].data(), 0, c, *sums);
      scatter_fit(gathered, beta_b, gathered.weights[system_b].data(), 1, c, *sums);
    }
  }
  return fits;
}

// The mean of `values` over the pixels of the same kind (surface or not) in each
// pixel's (2s+1)^2 neighbourhood.
std::vector<float> box_same_kind(const FeatureFrame& frame, const std::vector<float>& values, int s) {
  std::vector<float> result(values.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, frame.height, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < frame.width; ++x) {
        const auto p = static_cast<std::size_t>(y * frame.width + x);
        float sum = 0.0f;
        int count = 0;
        for (int qy = std::max(0, y - s); qy <= std::min(frame.height - 1, y + s); ++qy)
          for (int qx = std::max(0, x - s); qx <= std::min(frame.width - 1, x + s); ++qx) {
            const auto q = static_cast<std::size_t>(qy * frame.width + qx);
            if (frame.surface(q) != frame.surface(p)) continue;
            sum += values[q];
            ++count;
          }
        result[p] = sum / static_cast<float>(count);
      }
  });
  return result;
}

// One pass: every candidate's fits, then per pixel the candidate with the smaller
// estimated error (the header's estimate). Returns the chosen fits of the two halves.
HalfSignal filter_pass(const FeatureFrame& frame, const HalfSignal& signal, const std::array<Guide, 2>& guides, bool shared,
                       const NforSettings& settings) {
  const Candidates candidates = candidates_of(settings);
  const std::size_t pixels = frame.pixels();
  const std::vector<Tap> taps = window_taps(settings);
  const int tiles_x = (frame.width + kTileWidth - 1) / kTileWidth, tiles_y = (frame.height + kTileHeight - 1) / kTileHeight;
  const std::array<GuidePlanes, 2> planes{GuidePlanes(guides[0]), GuidePlanes(shared ? guides[0] : guides[1])};
  // Collaborative: fits on a grid, each reconstructing the pixels within `reach`.
  const bool collaborative = settings.fit_stride > 0;
  const int grid = std::max(1, settings.fit_stride);
  const int reach = collaborative ? std::min(settings.dense_radius, settings.radius) : 0;
  // Collaborative, the sums of each pixel's reconstructions; then (and otherwise)
  // its fits, with weight 1.
  std::vector<PixelSums> sums(pixels);
  const auto store = [&sums](std::size_t p, const PixelFits& fits) {
    for (std::size_t c = 0; c < kMaxCandidates; ++c) {
      sums[p].halves[0][c] = Float4{fits.a[c].x, fits.a[c].y, fits.a[c].z, 1.0f};
      sums[p].halves[1][c] = Float4{fits.b[c].x, fits.b[c].y, fits.b[c].z, 1.0f};
    }
  };
  // Bands of whole tile rows at least 2 reach high: the bands of one phase (every
  // other band) never write the same pixel, so each pixel's sums are added in the
  // same order (phase, band, tile, pixel) whatever the threads.
  const int band_tiles = std::max(1, (2 * reach + kTileHeight - 1) / kTileHeight);
  const int bands = (tiles_y + band_tiles - 1) / band_tiles;
  struct Scratch {
    TileDistances tile;
    GatheredTaps gathered;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  const auto fit_band = [&](int band) {
    Scratch& local = scratch.local();
    TileDistances& tile = local.tile;
    local.gathered.reserve(taps.size());
    for (int tile_y = band * band_tiles; tile_y < std::min(tiles_y, (band + 1) * band_tiles); ++tile_y)
      for (int tile_x = 0; tile_x < tiles_x; ++tile_x) {
        tile.x0 = tile_x * kTileWidth;
        tile.y0 = tile_y * kTileHeight;
        tile.x1 = std::min(frame.width, tile.x0 + kTileWidth);
        tile.y1 = std::min(frame.height, tile.y0 + kTileHeight);
        tile.f = settings.patch_radius;
        tile.compute(frame, planes, shared ? 1 : 2, taps);
        for (int y = tile.y0; y < tile.y1; ++y)
          for (int x = tile.x0; x < tile.x1; ++x)
            if (x % grid == 0 && y % grid == 0) {
              const PixelFits own = fit_pixel(frame, signal, guides, shared, candidates, taps, &tile, local.gathered, x, y,
                                              settings, reach, collaborative ? &sums : nullptr);
              if (!collaborative) store(static_cast<std::size_t>(y * frame.width + x), own);
            }
      }
  };
  for (int phase = 0; phase < 2; ++phase)
    tbb::parallel_for(tbb::blocked_range<int>(0, (bands - phase + 1) / 2), [&](const tbb::blocked_range<int>& range) {
      for (int i = range.begin(); i != range.end(); ++i) fit_band(2 * i + phase);
    });
  if (collaborative) {
    // Each pixel: the weighted mean of its reconstructions; a pixel that received
    // none (no fit centre near it found it similar) is fitted in its own window.
    std::vector<std::size_t> unreached;
    const std::size_t count = static_cast<std::size_t>(candidates.count);
    for (std::size_t p = 0; p < pixels; ++p) {
      bool reached = true;
      for (std::size_t c = 0; c < count; ++c) reached = reached && sums[p].halves[0][c][3] > 0.0f && sums[p].halves[1][c][3] > 0.0f;
      if (!reached) {
        unreached.push_back(p);
        continue;
      }
      for (std::array<Float4, kMaxCandidates>& half : sums[p].halves)
        for (Float4& sum : half) {
          const glm::vec3 mean = glm::max(glm::vec3(sum[0], sum[1], sum[2]) / sum[3], glm::vec3(0.0f));
          sum = Float4{mean.x, mean.y, mean.z, 1.0f};
        }
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, unreached.size()), [&](const tbb::blocked_range<std::size_t>& range) {
      Scratch& local = scratch.local();
      local.gathered.reserve(taps.size());
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        const std::size_t p = unreached[i];
        const int x = static_cast<int>(p % static_cast<std::size_t>(frame.width));
        const int y = static_cast<int>(p / static_cast<std::size_t>(frame.width));
        store(p, fit_pixel(frame, signal, guides, shared, candidates, taps, nullptr, local.gathered, x, y, settings, 0, nullptr));
      }
    });
  }
  const auto fit = [&sums](std::size_t p, std::size_t half, std::size_t c) {
    const Float4& value = sums[p].halves[half][c];
    return glm::vec3(value[0], value[1], value[2]);
  };
  std::vector<std::vector<float>> errors;
  for (std::size_t c = 0; c < static_cast<std::size_t>(candidates.count) && candidates.count > 1; ++c) {
    std::vector<float> error(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
      const float la = luminance(fit(p, 0, c)), lb = luminance(fit(p, 1, c));
      const float ya = luminance(signal.a[p]), yb = luminance(signal.b[p]);
      const float half_error = 0.5f * ((la - yb) * (la - yb) + (lb - ya) * (lb - ya)) - signal.variance[p];
      const float fit_variance = 0.5f * (la - lb) * (la - lb);
      const float mean = 0.5f * (la + lb);
      error[p] = (half_error - 0.5f * fit_variance) / (mean * mean + 0.01f);
    }
    errors.push_back(box_same_kind(frame, error, settings.selection_radius));
  }
  HalfSignal result;
  result.a.resize(pixels);
  result.b.resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < errors.size(); ++c)
      if (errors[c][p] < errors[best][p]) best = c;
    result.a[p] = fit(p, 0, best);
    result.b[p] = fit(p, 1, best);
  }
  return result;
}

}  // namespace

std::vector<glm::vec3> filter_nfor(const FeatureFrame& frame, const HalfSignal& signal, const NforSettings& settings) {
  // Pass 1: each half weighted by the other.
  const Guide from_a{&signal.a, &signal.variance}, from_b{&signal.b, &signal.variance};
  if (!settings.second_pass) return filter_pass(frame, signal, {from_b, from_a}, false, settings).mean();
  // Before a second pass the first takes only the narrow bandwidth: the choice pays
  // in the last pass (0.00833 against 0.00841 with it in both, at 86% of the cost).
  NforSettings narrow = settings;
  narrow.wide_bandwidth = 0.0f;
  narrow.fit_stride = settings.first_fit_stride;
  const HalfSignal first = filter_pass(frame, signal, {from_b, from_a}, false, narrow);
  // Pass 2: both halves weighted by the first pass's output; the variance of
  // its luminance is a quarter of the squared difference of the filtered halves.
  const std::vector<glm::vec3> guide = first.mean();
  std::vector<float> raw(frame.pixels());
  for (std::size_t p = 0; p < raw.size(); ++p) {
    const float d = luminance(first.a[p]) - luminance(first.b[p]);
    raw[p] = 0.25f * d * d;
  }
  // The halves' difference misses the bias the two fits share: with no floor the
  // weights reject neighbours whose difference the affine fit explains (gradients).
  for (std::size_t p = 0; p < raw.size(); ++p) raw[p] = std::max(raw[p], kGuideVarianceFloor * signal.variance[p]);
  const std::vector<float> guide_variance = box_same_kind(frame, raw, 1);
  const Guide from_first{&guide, &guide_variance};
  return filter_pass(frame, signal, {from_first, from_first}, true, settings).mean();
}

}  // namespace camanim::denoise
