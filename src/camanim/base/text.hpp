// Small text helpers shared by the CLI and the file readers: exact number
// formatting for exports and "did you mean" suggestions for typos.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace camanim {

// Shortest decimal text that reads back as exactly the same double.
std::string format_double(double value);

// First non-empty line of a library message, without trailing blanks (one-line errors).
std::string first_line(const std::string& text);

// Levenshtein distance between two strings (byte-wise).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate within two edits of `word`, or "" when none is close.
std::string closest_match(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace camanim
