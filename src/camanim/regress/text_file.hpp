// Text files of regression runs (sidecars, goldens, reports), written atomically:
// a hidden temporary next to the target, renamed over it when complete.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace camanim {

// Creates missing parent folders. Throws OutputError "file: problem" on failure,
// leaving no partial file behind.
void write_text_file(const std::filesystem::path& file, std::string_view contents);

// The whole file; throws InputError "file: cannot open" when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

}  // namespace camanim
