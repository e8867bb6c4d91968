// The frame-list parser of --frames (and of `limner submit`), with what a
// farm does with a list: split it into chunks, and write it back as the
// shortest spec. Besides crashes it checks what is known of a valid list
// (io/frame_list.h): frames are distinct and non-negative, the chunks put
// together are the list, and the written spec reads back as the same list.
#include "fuzz_support.h"

#include "io/frame_list.h"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view spec = limner::fuzz::as_text(data, size);
  limner::fuzz::expect_only_input_errors([&] {
    const limner::SourceLocation where = limner::fuzz::input_location("--frames");
    const std::vector<int> frames = limner::parse_frame_list(spec, where);
    if (frames.empty() || frames.size() > limner::kMaxFrameListLength) limner::fuzz::finding("a list of no or too many frames was accepted");
    std::vector<int> sorted = frames;
    std::sort(sorted.begin(), sorted.end());
    if (sorted.front() < 0 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      limner::fuzz::finding("a negative or repeated frame was accepted");
    const std::string written = limner::format_frame_list(frames);
    if (limner::parse_frame_list(written, where) != frames)
      limner::fuzz::finding("'" + written + "' does not read back as the list it was written from");
    // A chunk size from the spec's length, so chunks of 1 to 64 frames occur
    // (larger for long lists: at most a thousand chunks, to keep inputs fast).
    const int chunk = std::max(int(size % 64) + 1, int(frames.size() / 1000) + 1);
    const int64_t chunks = limner::chunk_count(frames.size(), chunk);
    std::vector<int> joined;
    for (int64_t index = 0; index < chunks; ++index) {
      const std::vector<int> part = limner::chunk_of(frames, index, chunk, where);
      if (part.empty() || int(part.size()) > chunk) limner::fuzz::finding("a chunk is empty or too long");
      joined.insert(joined.end(), part.begin(), part.end());
    }
    if (joined != frames) limner::fuzz::finding("the chunks put together are not the list");
  });
  return 0;
}
