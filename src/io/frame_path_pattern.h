// Output paths of a frame sequence (DESIGN.md §5): each run of '#' is the
// frame number zero-padded to the run's length ("shot.####.exr" → shot.0042.exr),
// and printf's %d / %0Nd do the same (shot.%04d.exr); "%%" is a literal '%'.
// A number wider than its padding is written whole (#### for 12345 → 12345).
#pragma once

#include "core/error.h"

#include <filesystem>
#include <string>
#include <vector>

namespace limner {

class FramePathPattern {
 public:
  // A '%' not followed by d, 0Nd or % is a BadInput error at `where`.
  FramePathPattern(std::string pattern, const SourceLocation& where);

  // Whether the pattern has a place for the frame number at all.
  bool has_frame_number() const { return has_frame_number_; }
  const std::string& text() const { return pattern_; }

  std::filesystem::path path_for(int frame) const;

 private:
  struct Piece {
    std::string literal;  // used when width < 0
    int width = -1;       // the frame number padded to this many digits (0: no padding)
  };
  std::string pattern_;
  std::vector<Piece> pieces_;
  bool has_frame_number_ = false;
};

}  // namespace limner
