// Small text helpers shared by the CLI and the file readers: exact number
// formatting for exports and "did you mean" suggestions for typos.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace camanim {

// Shortest decimal text that reads back as exactly the same double.
std::string format_double(double value);

// "1 frame", "3 frames": a count with its noun in the right number (regular
// English plurals: the noun + "s").
std::string count_of(std::size_t count, std::string_view noun);

// Whether a choice such as `--animation 2` names an item by its index: one to nine decimal digits.
bool is_index_text(std::string_view text);

// First non-empty line of a library message, without trailing blanks (one-line
// errors), or `fallback` when the message is empty.
std::string first_line(const std::string& text, std::string_view fallback = {});

// "key=value key=value ...": one-line settings descriptions for headers and fingerprints.
class KeyValueText {
 public:
  KeyValueText& add(std::string_view key, std::string_view value);
  // Appends another description's pairs.
  KeyValueText& append(std::string_view pairs);
  const std::string& str() const { return text_; }

 private:
  std::string text_;
};

// Levenshtein distance between two strings (byte-wise).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate within two edits of `word`, or "" when none is close.
std::string closest_match(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace camanim
