// Frame lists and output patterns: small hand-written parsers so that every
// error can quote the item it is about.
#include "camanim/sequence/frame_list.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "camanim/base/errors.hpp"

namespace camanim {
namespace {

std::string_view trim(std::string_view text) {
  const std::size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const std::size_t end = text.find_last_not_of(" \t");
  return text.substr(begin, end - begin + 1);
}

// The items of one list; `source` ("--frames", or a manifest's "file: cases[2].frames") starts every message.
struct FrameListParser {
  std::string_view source;
  int frame_count = 0;

  [[noreturn]] void fail(std::string_view item, const std::string& problem) const {
    throw InputError(std::string(source) + ": '" + std::string(item) + "': " + problem);
  }

  // A non-negative decimal integer, spaces around it allowed.
  int number(std::string_view item, std::string_view text, const char* what) const {
    text = trim(text);
    if (text.empty()) fail(item, std::string("missing ") + what);
    if (text.front() == '-') fail(item, std::string("negative ") + what + " (frames are numbered from 0)");
    const std::string_view written = text;
    if (text.front() == '+') text.remove_prefix(1);
    // from_chars takes a sign of its own: "+-5" would be -5 (found by fuzz_frame_list).
    if (text.empty() || text.front() < '0' || text.front() > '9')
      fail(item, std::string("bad ") + what + " '" + std::string(written) + "'");
    int value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec == std::errc::result_out_of_range) fail(item, std::string(what) + " too large");
    if (ec != std::errc() || ptr != end || text.empty()) fail(item, std::string("bad ") + what + " '" + std::string(text) + "'");
    return value;
  }

  void check_in_shot(int frame) const {
    if (frame < frame_count) return;
    if (frame_count <= 0)
      throw InputError(std::string(source) + ": frame " + std::to_string(frame) + " is beyond the shot, which has no frames");
    throw InputError(std::string(source) + ": frame " + std::to_string(frame) + " is beyond the shot's last frame " +
                     std::to_string(frame_count - 1));
  }

  void add_item(std::string_view item, std::vector<int>& frames) const {
    std::string_view range = item;
    std::optional<int> step;
    if (const std::size_t colon = item.find(':'); colon != std::string_view::npos) {
      range = item.substr(0, colon);
      const std::string_view step_text = trim(item.substr(colon + 1));
      int value = 0;
      const char* end = step_text.data() + step_text.size();
      const auto [ptr, ec] = std::from_chars(step_text.data(), end, value);
      if (step_text.empty() || ec != std::errc() || ptr != end || value <= 0)
        fail(item, "bad step '" + std::string(step_text) + "' (a positive integer)");
      step = value;
    }
    // A range is "A-B" or Blender's "A..B"; "A-" and "A.." run to the last frame.
    // A '-' after the first non-space character separates a range; a leading
    // one is a minus sign, reported by number().
    const std::string_view trimmed = trim(range);
    std::size_t separator = trimmed.find("..");
    std::size_t separator_length = 2;
    if (separator == std::string_view::npos) {
      separator = trimmed.find('-', 1);
      separator_length = 1;
    }
    if (separator == std::string_view::npos) {
      if (step) fail(item, "a step needs a range (A-B:S)");
      const int frame = number(item, trimmed, "frame");
      check_in_shot(frame);
      frames.push_back(frame);
      return;
    }
    const int first = number(item, trimmed.substr(0, separator), "range start");
    const std::string_view end_text = trim(trimmed.substr(separator + separator_length));
    const bool open_ended = end_text.empty();
    const int last = open_ended ? frame_count - 1 : number(item, end_text, "range end");
    if (open_ended) {
      check_in_shot(first);
    } else {
      if (last < first) fail(item, "range end before start");
      check_in_range_end(item, first, last);
    }
    const int stride = step.value_or(1);
    // Widened so that first + stride cannot overflow near INT_MAX.
    for (long long frame = first; frame <= last; frame += stride) frames.push_back(static_cast<int>(frame));
  }

  // A range's end past the shot is usually "to the end": say how to write that.
  void check_in_range_end(std::string_view item, int first, int last) const {
    if (last < frame_count || first >= frame_count) return check_in_shot(last);
    fail(item, "frame " + std::to_string(last) + " is beyond the shot's last frame " + std::to_string(frame_count - 1) +
                   " (write '" + std::to_string(first) + "-' for frames " + std::to_string(first) + " to the end)");
  }
};

struct Placeholder {
  std::size_t begin = 0;   // index of the first placeholder character
  std::size_t length = 0;  // characters replaced
  int width = 0;           // minimum digits
};

[[noreturn]] void pattern_error(std::string_view pattern, const std::string& problem) {
  throw InputError("-o: pattern '" + std::string(pattern) + "' " + problem);
}

// Finds the one placeholder ("%%" is a literal and skipped).
Placeholder find_placeholder(std::string_view pattern) {
  std::optional<Placeholder> found;
  auto record = [&](Placeholder placeholder) {
    if (found) pattern_error(pattern, "has more than one frame placeholder");
    found = placeholder;
  };
  for (std::size_t i = 0; i < pattern.size();) {
    if (pattern[i] == '#') {
      std::size_t j = i;
      while (j < pattern.size() && pattern[j] == '#') ++j;
      record({i, j - i, static_cast<int>(j - i)});
      i = j;
    } else if (pattern[i] == '%') {
      if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
        i += 2;
        continue;
      }
      std::size_t j = i + 1;
      int width = 0;
      if (j < pattern.size() && pattern[j] == '0') {
        ++j;
        const std::size_t digits = j;
        while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9') ++j;
        if (j == digits || j - digits > 2) {
          pattern_error(pattern, "has an unsupported placeholder (use #### or %04d)");
        }
        std::from_chars(pattern.data() + digits, pattern.data() + j, width);
      }
      if (j >= pattern.size() || pattern[j] != 'd') {
        pattern_error(pattern, "has an unsupported placeholder (use #### or %04d)");
      }
      record({i, j + 1 - i, width});
      i = j + 1;
    } else {
      ++i;
    }
  }
  if (!found) pattern_error(pattern, "has no frame placeholder (#### or %04d)");
  return *found;
}

// Copies text, turning "%%" into '%'.
void append_literal(std::string& out, std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '%' && i + 1 < text.size() && text[i + 1] == '%') ++i;
  }
}

}  // namespace

std::vector<int> parse_frame_list(std::string_view text, int frame_count, std::string_view source) {
  const FrameListParser parser{source, frame_count};
  std::vector<int> frames;
  const std::string_view whole = trim(text);
  if (whole.empty() || whole == "all") {
    for (int frame = 0; frame < frame_count; ++frame) frames.push_back(frame);
    return frames;
  }
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = whole.find(',', begin);
    const std::string_view item =
        trim(whole.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin));
    if (item.empty()) parser.fail(text, "empty item between commas");
    parser.add_item(item, frames);
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

void validate_frame_pattern(std::string_view pattern) { find_placeholder(pattern); }

std::filesystem::path frame_output_path(std::string_view pattern, int frame) {
  assert(frame >= 0);
  const Placeholder placeholder = find_placeholder(pattern);
  std::string digits = std::to_string(frame);
  if (digits.size() < static_cast<std::size_t>(placeholder.width)) {
    digits.insert(0, static_cast<std::size_t>(placeholder.width) - digits.size(), '0');
  }
  std::string out;
  append_literal(out, pattern.substr(0, placeholder.begin));
  out += digits;
  append_literal(out, pattern.substr(placeholder.begin + placeholder.length));
  return std::filesystem::path(out);
}

std::vector<int> existing_frames(std::string_view pattern) {
  namespace fs = std::filesystem;
  const Placeholder placeholder = find_placeholder(pattern);
  std::string prefix, suffix;
  append_literal(prefix, pattern.substr(0, placeholder.begin));
  append_literal(suffix, pattern.substr(placeholder.begin + placeholder.length));
  if (suffix.find('/') != std::string::npos) pattern_error(pattern, "has its frame placeholder in a folder name");
  const std::size_t slash = prefix.rfind('/');
  const fs::path folder = slash == std::string::npos ? fs::path(".") : fs::path(prefix.substr(0, slash + 1));
  const std::string name_prefix = slash == std::string::npos ? prefix : prefix.substr(slash + 1);

  std::vector<int> frames;
  std::error_code error;
  for (fs::directory_iterator entry(folder, error), end; !error && entry != end; entry.increment(error)) {
    const std::string name = entry->path().filename().string();
    if (name.size() <= name_prefix.size() + suffix.size() || !name.starts_with(name_prefix) || !name.ends_with(suffix))
      continue;
    const std::string_view digits = std::string_view(name).substr(name_prefix.size(), name.size() - name_prefix.size() - suffix.size());
    if (digits.front() < '0' || digits.front() > '9') continue;
    int frame = 0;
    const auto [end_of_number, parse_error] = std::from_chars(digits.data(), digits.data() + digits.size(), frame);
    if (parse_error != std::errc{} || end_of_number != digits.data() + digits.size() || digits.size() > 9) continue;
    // Only the exact spelling the pattern gives (padding included) counts.
    if (frame_output_path(pattern, frame).filename() == name) frames.push_back(frame);
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

}  // namespace camanim
