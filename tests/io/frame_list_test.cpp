// Frame lists, chunks and output patterns as farms use them.
#include "io/frame_list.h"
#include "io/frame_path_pattern.h"

#include <gtest/gtest.h>

#include <numeric>

namespace limner {
namespace {

std::vector<int> range(int first, int last, int step = 1) {
  std::vector<int> out;
  for (int f = first; f <= last; f += step) out.push_back(f);
  return out;
}

std::vector<int> parse(const std::string& spec) { return parse_frame_list(spec, SourceLocation{"--frames " + spec}); }

TEST(FrameList, RangesListsAndSteps) {
  EXPECT_EQ(parse("1-48"), range(1, 48));
  EXPECT_EQ(parse("7"), std::vector<int>({7}));
  EXPECT_EQ(parse("1,3,5-9"), std::vector<int>({1, 3, 5, 6, 7, 8, 9}));
  const std::vector<int> stepped = parse("1001-1100x4");
  EXPECT_EQ(stepped.size(), 25u);
  EXPECT_EQ(stepped.front(), 1001);
  EXPECT_EQ(stepped[1], 1005);
  EXPECT_EQ(stepped.back(), 1097);
  EXPECT_EQ(parse(" 10-12 , 1 "), std::vector<int>({10, 11, 12, 1}));  // order as written
  EXPECT_EQ(parse("0-4x10"), std::vector<int>({0}));
}

TEST(FrameList, BadSpecsAreErrors) {
  for (const char* spec : {"", "1-", "-3", "5-1", "1,,2", "1-10x0", "1-10x", "a-b", "1-10y2", "1,1", "1-5,3", "1.5",
                           "0-2000000000", "0-10000000"}) {
    try {
      parse(spec);
      ADD_FAILURE() << "accepted '" << spec << "'";
    } catch (const Error& error) {
      EXPECT_EQ(error.kind(), ErrorKind::BadInput) << spec;
      EXPECT_NE(std::string(error.what()).find("--frames"), std::string::npos) << error.what();
    }
  }
}

TEST(FrameList, ChunksCoverTheListOnceInOrder) {
  const std::vector<int> frames = range(1001, 1100);
  EXPECT_EQ(chunk_count(frames.size(), 4), 25);
  EXPECT_EQ(chunk_count(frames.size(), 7), 15);  // 14 full chunks and one of 2
  EXPECT_EQ(chunk_of(frames, 0, 4, {}), std::vector<int>({1001, 1002, 1003, 1004}));
  EXPECT_EQ(chunk_of(frames, 24, 4, {}), std::vector<int>({1097, 1098, 1099, 1100}));
  EXPECT_EQ(chunk_of(frames, 14, 7, {}), std::vector<int>({1099, 1100}));
  // Every chunk together: the list, each frame once.
  std::vector<int> joined;
  for (int64_t i = 0; i < chunk_count(frames.size(), 7); ++i) {
    const std::vector<int> chunk = chunk_of(frames, i, 7, {});
    joined.insert(joined.end(), chunk.begin(), chunk.end());
  }
  EXPECT_EQ(joined, frames);
  // Chunks of a stepped list index the list, not frame numbers.
  EXPECT_EQ(chunk_of(parse("1001-1100x4"), 1, 2, {}), std::vector<int>({1009, 1013}));
  EXPECT_THROW(chunk_of(frames, 25, 4, {}), Error);
  EXPECT_THROW(chunk_of(frames, -1, 4, {}), Error);
  EXPECT_THROW(chunk_of(frames, 0, 0, {}), Error);
}

TEST(FrameList, FormatsShortSpecsThatParseBack) {
  EXPECT_EQ(format_frame_list(range(1, 48)), "1-48");
  EXPECT_EQ(format_frame_list({1, 3, 5, 6, 7, 8, 9}), "1-5x2,6-9");
  EXPECT_EQ(format_frame_list(range(1001, 1100, 4)), "1001-1097x4");
  for (const std::string spec : {"1,3,5-9", "1001-1100x4", "4,2,9-12", "7"})
    EXPECT_EQ(parse(format_frame_list(parse(spec))), parse(spec)) << spec;
}

TEST(FramePathPattern, HashRunsAndPrintf) {
  const SourceLocation where{"-o"};
  EXPECT_EQ(FramePathPattern("shot.####.exr", where).path_for(42), "shot.0042.exr");
  EXPECT_EQ(FramePathPattern("shot.#.png", where).path_for(42), "shot.42.png");
  EXPECT_EQ(FramePathPattern("shot.###.png", where).path_for(12345), "shot.12345.png");
  EXPECT_EQ(FramePathPattern("shot.%04d.exr", where).path_for(7), "shot.0007.exr");
  EXPECT_EQ(FramePathPattern("shot.%d.exr", where).path_for(7), "shot.7.exr");
  EXPECT_EQ(FramePathPattern("v##/shot_######.tif", where).path_for(1001), "v1001/shot_001001.tif");
  EXPECT_EQ(FramePathPattern("100%%_%03d.png", where).path_for(5), "100%_005.png");
  EXPECT_TRUE(FramePathPattern("a.#.png", where).has_frame_number());
  const FramePathPattern still("still.png", where);
  EXPECT_FALSE(still.has_frame_number());
  EXPECT_EQ(still.path_for(9), "still.png");
  EXPECT_THROW(FramePathPattern("shot.%s.png", where), Error);
  EXPECT_THROW(FramePathPattern("shot.%.png", where), Error);
  EXPECT_THROW(FramePathPattern("shot.%4d.png", where), Error);
}

}  // namespace
}  // namespace limner
