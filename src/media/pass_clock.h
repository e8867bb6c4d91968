// Wall-clock time of the frame's image-space passes, by pass, for the media
// bench (bench/media_bench.cpp prints them): speed is measured there, so a
// frame records its passes' times only when asked.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace limner {

struct PassTime {
  std::string pass;
  double seconds = 0.0;  // summed over the pass's runs in one frame (one per layer)
};

// Adds the time from its construction to its destruction to `pass` in
// `times`; does nothing when `times` is null.
class PassClock {
 public:
  PassClock(std::vector<PassTime>* times, const char* pass) : times_(times), pass_(pass) {
    if (times_) start_ = std::chrono::steady_clock::now();
  }
  ~PassClock() {
    if (!times_) return;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    for (PassTime& time : *times_)
      if (time.pass == pass_) {
        time.seconds += seconds;
        return;
      }
    times_->push_back({pass_, seconds});
  }
  PassClock(const PassClock&) = delete;
  PassClock& operator=(const PassClock&) = delete;

 private:
  std::vector<PassTime>* times_;
  const char* pass_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace limner
