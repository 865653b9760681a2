// The `camanim sample` export: one line per frame in JSON Lines or CSV, with
// every number printed so that it reads back as exactly the same double.
#pragma once

#include <array>
#include <optional>
#include <ostream>
#include <string_view>

#include "camanim/sequence/shot.hpp"

namespace camanim {

enum class SampleFormat { jsonl, csv };

struct SampleFormatInfo {
  SampleFormat value;
  std::string_view name;
};

inline constexpr std::array<SampleFormatInfo, 2> kSampleFormats{{
    {SampleFormat::jsonl, "jsonl"},
    {SampleFormat::csv, "csv"},
}};

std::optional<SampleFormat> parse_sample_format(std::string_view name);

// jsonl: {"frame":0,"time":0,"position":[x,y,z],"rotation":[x,y,z,w],"vfov":45,"speed":1.5}
// csv:   header frame,time,px,py,pz,qx,qy,qz,qw,vfov,speed then one row per frame.
// Rotations are printed with w >= 0.
void write_samples(const Shot& shot, SampleFormat format, std::ostream& out);

}  // namespace camanim
