// Frame numbers wider than any fixed buffer (io/frame_path_pattern.h).
#include "io/frame_path_pattern.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

TEST(FramePathPattern, RunsOfAnyLengthPadLikePrintf) {
  const SourceLocation where{"-o"};
  // 32 or more '#' were cut by a char[32] buffer: every frame got one name.
  const std::string hashes(40, '#');
  EXPECT_EQ(FramePathPattern("f." + hashes + ".png", where).path_for(7), "f." + std::string(39, '0') + "7.png");
  EXPECT_EQ(FramePathPattern("f." + hashes + ".png", where).path_for(-7), "f.-" + std::string(38, '0') + "7.png");
  EXPECT_EQ(FramePathPattern("f.%099d.png", where).path_for(12), "f." + std::string(97, '0') + "12.png");
  EXPECT_EQ(FramePathPattern("f.####.png", where).path_for(-3), "f.-003.png");  // as printf("%04d", -3)
  EXPECT_EQ(FramePathPattern("f.#.png", where).path_for(-2147483647 - 1), "f.-2147483648.png");
}

}  // namespace
}  // namespace limner
