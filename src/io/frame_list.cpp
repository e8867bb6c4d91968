#include "io/frame_list.h"

#include <algorithm>
#include <charconv>
#include <set>

namespace limner {

namespace {

bool read_number(std::string_view text, long long& out) {
  if (text.empty() || text.size() > 12) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  return std::from_chars(text.data(), text.data() + text.size(), out).ec == std::errc();
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

}  // namespace

std::vector<int> parse_frame_list(std::string_view spec, const SourceLocation& where) {
  const std::string shown(spec);
  auto fail = [&](const std::string& message) {
    throw_input_error(where, "frame list '" + shown + "': " + message +
                                 " (expected e.g. 1-48, 1,3,5-9 or 1001-1100x4)");
  };
  if (trimmed(spec).empty()) fail("it is empty");
  std::vector<int> frames;
  std::set<int> seen;
  size_t start = 0;
  while (start <= spec.size()) {
    const size_t comma = spec.find(',', start);
    const std::string_view item = trimmed(spec.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    start = comma == std::string_view::npos ? spec.size() + 1 : comma + 1;
    if (item.empty()) fail("an item between commas is empty");
    long long first = 0, last = 0, step = 1;
    const size_t dash = item.find('-');
    if (dash == std::string_view::npos) {
      if (!read_number(item, first)) fail("'" + std::string(item) + "' is not a frame number");
      last = first;
    } else {
      std::string_view rest = item.substr(dash + 1);
      const size_t by = rest.find('x');
      if (by != std::string_view::npos) {
        if (!read_number(rest.substr(by + 1), step) || step < 1)
          fail("the step after 'x' in '" + std::string(item) + "' must be a whole number of 1 or more");
        rest = rest.substr(0, by);
      }
      if (!read_number(item.substr(0, dash), first) || !read_number(rest, last))
        fail("'" + std::string(item) + "' is not a range FIRST-LAST or FIRST-LASTxSTEP of frame numbers");
      if (first > last) fail("the range '" + std::string(item) + "' runs backwards");
    }
    if (last > 1000000000LL) fail("frame numbers above 1000000000 are not supported");
    if ((last - first) / step + 1 + static_cast<long long>(frames.size()) > static_cast<long long>(kMaxFrameListLength))
      fail("it holds more than " + std::to_string(kMaxFrameListLength) + " frames");
    for (long long frame = first; frame <= last; frame += step) {
      if (!seen.insert(int(frame)).second) fail("frame " + std::to_string(frame) + " is listed twice");
      frames.push_back(int(frame));
    }
  }
  return frames;
}

int64_t chunk_count(size_t frames, int chunk) {
  if (chunk < 1) return 0;
  return (int64_t(frames) + chunk - 1) / chunk;
}

std::vector<int> chunk_of(const std::vector<int>& frames, int64_t index, int chunk, const SourceLocation& where) {
  if (chunk < 1) throw_input_error(where, "--chunk must be 1 or more, got " + std::to_string(chunk));
  const int64_t chunks = chunk_count(frames.size(), chunk);
  if (index < 0 || index >= chunks)
    throw_input_error(where, "chunk index " + std::to_string(index) + " is out of range: " + std::to_string(frames.size()) +
                                 " frames in chunks of " + std::to_string(chunk) + " make chunks 0 to " +
                                 std::to_string(chunks - 1));
  const size_t begin = size_t(index) * size_t(chunk);
  const size_t end = std::min(frames.size(), begin + size_t(chunk));
  return std::vector<int>(frames.begin() + begin, frames.begin() + end);
}

std::string format_frame_list(const std::vector<int>& frames) {
  std::string out;
  size_t i = 0;
  while (i < frames.size()) {
    // The longest run with one step from frames[i].
    size_t j = i + 1;
    const long long step = j < frames.size() ? (long long)frames[j] - frames[i] : 1;
    while (step >= 1 && j < frames.size() && (long long)frames[j] - frames[j - 1] == step) ++j;
    if (!out.empty()) out += ",";
    if (j - i >= 3 || (j - i == 2 && step == 1)) {
      out += std::to_string(frames[i]) + "-" + std::to_string(frames[j - 1]);
      if (step > 1) out += "x" + std::to_string(step);
      i = j;
    } else {
      out += std::to_string(frames[i]);
      ++i;
    }
  }
  return out;
}

}  // namespace limner
