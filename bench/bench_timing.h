// Timing helpers shared by the benchmarks in bench/ (each *.cpp there is a
// program of its own; this header is not).
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace limner::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

inline double seconds(const std::function<void()>& work) {
  const auto start = Clock::now();
  work();
  return seconds_since(start);
}

inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Median of `runs` timings of `work`, after `warmups` untimed runs.
inline double median_seconds(int runs, const std::function<void()>& work, int warmups = 1) {
  for (int i = 0; i < warmups; ++i) work();
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) times.push_back(seconds(work));
  return median(times);
}

}  // namespace limner::bench
