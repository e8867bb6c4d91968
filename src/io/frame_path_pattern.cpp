#include "io/frame_path_pattern.h"

#include <cstdint>
#include <cstdlib>

namespace limner {

FramePathPattern::FramePathPattern(std::string pattern, const SourceLocation& where) : pattern_(std::move(pattern)) {
  std::string literal;
  auto flush = [&] {
    if (!literal.empty()) pieces_.push_back(Piece{std::move(literal), -1});
    literal.clear();
  };
  for (size_t i = 0; i < pattern_.size();) {
    const char c = pattern_[i];
    if (c == '#') {
      size_t run = 0;
      while (i < pattern_.size() && pattern_[i] == '#') ++run, ++i;
      flush();
      pieces_.push_back(Piece{"", int(run)});
      has_frame_number_ = true;
    } else if (c == '%') {
      if (i + 1 < pattern_.size() && pattern_[i + 1] == '%') {
        literal += '%';
        i += 2;
        continue;
      }
      // %d or %0Nd (N up to two digits).
      size_t j = i + 1;
      int width = 0;
      if (j < pattern_.size() && pattern_[j] == '0') {
        ++j;
        const size_t digits_start = j;
        while (j < pattern_.size() && j - digits_start < 2 && pattern_[j] >= '0' && pattern_[j] <= '9')
          width = width * 10 + (pattern_[j++] - '0');
        if (j == digits_start) width = -1;
      }
      if (width < 0 || j >= pattern_.size() || pattern_[j] != 'd')
        throw_input_error(where, "output pattern '" + pattern_ +
                                     "': '%' must start %d or %0Nd (the frame number, e.g. %04d), or be written %%");
      flush();
      pieces_.push_back(Piece{"", width});
      has_frame_number_ = true;
      i = j + 1;
    } else {
      literal += c;
      ++i;
    }
  }
  flush();
}

std::filesystem::path FramePathPattern::path_for(int frame) const {
  std::string out;
  for (const Piece& piece : pieces_) {
    if (piece.width < 0) {
      out += piece.literal;
      continue;
    }
    // printf's %0*d, without a buffer that a run of 32 or more '#' would overflow.
    const std::string digits = std::to_string(std::abs(int64_t(frame)));
    const size_t sign = frame < 0 ? 1 : 0;
    if (sign) out += '-';
    if (size_t(piece.width) > digits.size() + sign) out.append(size_t(piece.width) - digits.size() - sign, '0');
    out += digits;
  }
  return out;
}

}  // namespace limner
