#include "camanim/regress/block_test.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"

namespace camanim {
namespace fs = std::filesystem;
using Json = nlohmann::json;

BlockStats block_stats(const std::vector<FrameBuffer>& batches, int block, std::uint64_t seed) {
  if (batches.size() < 2 || block < 1) throw InternalError("block_stats: needs two batches and a positive block size");
  BlockStats s;
  s.width = batches.front().width;
  s.height = batches.front().height;
  s.block = block;
  s.blocks_x = (s.width + block - 1) / block;
  s.blocks_y = (s.height + block - 1) / block;
  s.batches = static_cast<int>(batches.size());
  s.seed = seed;
  const std::size_t cells = static_cast<std::size_t>(s.blocks_x) * s.blocks_y * 3;
  s.mean.assign(cells, 0.0);
  s.variance.assign(cells, 0.0);
  std::vector<double> count(cells / 3, 0.0);
  const double k = static_cast<double>(batches.size());
  for (const FrameBuffer& b : batches)
    if (b.width != s.width || b.height != s.height) throw InternalError("block_stats: batch sizes differ");
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const std::size_t cell = static_cast<std::size_t>(y / block) * s.blocks_x + static_cast<std::size_t>(x / block);
      count[cell] += 1.0;
      const std::size_t pixel = (static_cast<std::size_t>(y) * s.width + x) * 4;
      for (int c = 0; c < 3; ++c) {
        double sum = 0.0, sum_sq = 0.0;
        for (const FrameBuffer& b : batches) sum += b.rgba[pixel + c];
        const double m = sum / k;
        for (const FrameBuffer& b : batches) sum_sq += (b.rgba[pixel + c] - m) * (b.rgba[pixel + c] - m);
        s.mean[cell * 3 + c] += m;
        s.variance[cell * 3 + c] += sum_sq / (k - 1.0) / k;  // variance of this pixel's mean
      }
    }
  for (std::size_t cell = 0; cell < count.size(); ++cell)
    for (int c = 0; c < 3; ++c) {
      s.mean[cell * 3 + c] /= count[cell];
      s.variance[cell * 3 + c] /= count[cell] * count[cell];
    }
  return s;
}

double normal_quantile(double p) {
  // Phi(x) = erfc(-x / sqrt 2) / 2 is increasing: bisect on [-40, 40].
  double low = -40.0, high = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (low + high);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

BlockTestResult block_test(const BlockStats& reference, const BlockStats& fresh, double alpha, double sigma_floor) {
  if (reference.width != fresh.width || reference.height != fresh.height || reference.block != fresh.block ||
      reference.mean.size() != fresh.mean.size())
    throw InputError("statistical reference is " + std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                     " in blocks of " + std::to_string(reference.block) + ", the new frame " + std::to_string(fresh.width) +
                     "x" + std::to_string(fresh.height) + " in blocks of " + std::to_string(fresh.block));
  BlockTestResult r;
  r.tests = static_cast<int>(fresh.mean.size());
  r.z_threshold = normal_quantile(1.0 - alpha / (2.0 * r.tests));
  for (std::size_t i = 0; i < fresh.mean.size(); ++i) {
    const double z = (fresh.mean[i] - reference.mean[i]) /
                     std::sqrt(fresh.variance[i] + reference.variance[i] + sigma_floor * sigma_floor);
    const double abs_z = std::isfinite(z) ? std::abs(z) : std::numeric_limits<double>::infinity();
    if (abs_z > r.z_threshold) ++r.tests_over;
    if (abs_z > r.max_abs_z || (i == 0)) {
      r.max_abs_z = abs_z;
      const int cell = static_cast<int>(i / 3);
      r.worst_block_x = cell % fresh.blocks_x;
      r.worst_block_y = cell / fresh.blocks_x;
      r.worst_channel = static_cast<int>(i % 3);
    }
  }
  r.failed = r.tests_over > 0;
  return r;
}

void write_block_stats(const fs::path& file, const BlockStats& s) {
  Json j = {{"width", s.width},   {"height", s.height},   {"block", s.block},     {"blocks_x", s.blocks_x},
            {"blocks_y", s.blocks_y}, {"batches", s.batches}, {"seed", s.seed}, {"mean", s.mean}, {"variance", s.variance}};
  write_file_atomically(file, j.dump() + "\n");
}

BlockStats read_block_stats(const fs::path& file) {
  const std::string text = read_input_file(file, "block statistics");
  try {
    const Json j = Json::parse(text);
    BlockStats s;
    s.width = j.at("width").get<int>();
    s.height = j.at("height").get<int>();
    s.block = j.at("block").get<int>();
    s.blocks_x = j.at("blocks_x").get<int>();
    s.blocks_y = j.at("blocks_y").get<int>();
    s.batches = j.at("batches").get<int>();
    s.seed = j.at("seed").get<std::uint64_t>();
    s.mean = j.at("mean").get<std::vector<double>>();
    s.variance = j.at("variance").get<std::vector<double>>();
    const std::size_t cells = static_cast<std::size_t>(s.blocks_x) * s.blocks_y * 3;
    if (s.mean.size() != cells || s.variance.size() != cells) throw InputError("block arrays do not match blocks_x x blocks_y x 3");
    return s;
  } catch (const Json::exception& e) {
    throw InputError(located_message(file.string(), "", std::string("not a block statistics file: ") + e.what()));
  } catch (const InputError& e) {
    throw InputError(located_message(file.string(), "", e.what()));
  }
}

}  // namespace camanim
