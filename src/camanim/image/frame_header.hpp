// The camanim header entries of a frame file (docs/output.md, "Frame metadata"):
// written as PNG tEXt chunks and EXR string attributes, and as "key=value" lines
// in ImageDescription for TIFF and JPEG, which drop unknown attributes.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "camanim/image/frame_output.hpp"

namespace camanim {

using HeaderEntries = std::vector<std::pair<std::string, std::string>>;

// The display transform's summary, the header's camanim:transform entry.
std::string transform_summary(FrameFormat format, const OutputSettings& settings, int bits);
// The header entries, in the order docs/output.md lists them.
HeaderEntries metadata_entries(const FrameMetadata& metadata, std::string transform);
void add_metadata(OIIO::ImageSpec& spec, FrameFormat format, const HeaderEntries& entries);

}  // namespace camanim
