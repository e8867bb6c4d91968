// Frame lists as render farms write them (DESIGN.md §5): "1-48", "1,3,5-9",
// "1001-1100x4" (every 4th frame from 1001: 1001, 1005, …, 1097), and the
// chunks a farm splits them into.
#pragma once

#include "core/error.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace limner {

// The most frames one list may hold (a typo such as 1-10000000 is an error, not an hour of allocation).
inline constexpr size_t kMaxFrameListLength = 1000000;

// Comma-separated items, each N, A-B (A ≤ B) or A-BxS (step S ≥ 1), frames
// non-negative integers, in the order written. A frame listed twice, an empty
// item, a reversed range or anything else is a BadInput error at `where`.
std::vector<int> parse_frame_list(std::string_view spec, const SourceLocation& where);

// How many chunks of `chunk` frames a list of `frames` frames makes: ⌈frames / chunk⌉.
int64_t chunk_count(size_t frames, int chunk);

// Chunk `index` (0-based) of `frames`: the list's elements
// [index·chunk, min(index·chunk + chunk, size)). So for "1001-1100" and
// chunk 4, index 0 is 1001–1004 and index 24 is 1097–1100. A chunk < 1 or an
// index outside [0, chunk_count) is a BadInput error at `where`.
std::vector<int> chunk_of(const std::vector<int>& frames, int64_t index, int chunk, const SourceLocation& where);

// The shortest spec naming `frames` ("1-4,9,11-15x2"), for job scripts and messages.
std::string format_frame_list(const std::vector<int>& frames);

}  // namespace limner
