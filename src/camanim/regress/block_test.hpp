// Statistical comparison of noisy renders: block means of linear RGB compared with
// a two-sample z-test (Welch's statistic) against variances estimated from batches.
//
// A frame is rendered as K independent batches (seeds differ). Per pixel p and
// channel c the batch values give a mean m_p and a sample variance s2_p (K - 1
// degrees of freedom). A block of N pixels has mean M = sum m_p / N and, because
// every pixel's random stream is independent, Var(M) = sum s2_p / (K N^2).
// Two estimates (reference, new) of the same block are compared with
//     z = (M_new - M_ref) / sqrt(Var_new + Var_ref + sigma_floor^2),
// Welch's statistic; with N (K - 1) >= 64 degrees of freedom per side the normal
// distribution replaces Student's t. A frame fails when any |z| exceeds the
// Bonferroni threshold Phi^-1(1 - alpha / (2 m)) for m tests (blocks x 3 channels),
// so the chance that an unchanged scene fails a frame is at most alpha.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "camanim/image/frame_buffer.hpp"

namespace camanim {

struct BlockStats {
  int width = 0, height = 0;   // of the frame
  int block = 16;              // block edge in pixels; edge blocks may be smaller
  int blocks_x = 0, blocks_y = 0;
  int batches = 0;
  std::uint64_t seed = 0;      // base seed the batches were rendered with
  std::vector<double> mean;      // blocks_y * blocks_x * 3: block mean of linear R, G, B
  std::vector<double> variance;  // same layout: variance of that mean estimate
};

// Statistics of K >= 2 batch renders of one frame (same size; rgba buffers).
BlockStats block_stats(const std::vector<FrameBuffer>& batches, int block, std::uint64_t seed);

struct BlockTestResult {
  int tests = 0;               // blocks x channels
  double z_threshold = 0.0;    // Bonferroni threshold on |z|
  double max_abs_z = 0.0;
  int worst_block_x = 0, worst_block_y = 0, worst_channel = 0;
  int tests_over = 0;          // tests with |z| > z_threshold
  bool failed = false;
};

// Throws InputError when the two statistics do not describe the same frame
// size and block layout.
BlockTestResult block_test(const BlockStats& reference, const BlockStats& fresh, double alpha, double sigma_floor);

// Phi^-1(p) for p in (0, 1), accurate to about 1e-12 (bisection on std::erfc).
double normal_quantile(double p);

// JSON sidecar of a statistical reference; write is atomic (OutputError),
// read throws InputError naming the file.
void write_block_stats(const std::filesystem::path& file, const BlockStats& stats);
BlockStats read_block_stats(const std::filesystem::path& file);

}  // namespace camanim
