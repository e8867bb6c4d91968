#include "io/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace limner {

ProgressMode parse_progress_mode(std::string_view text, const SourceLocation& where) {
  if (text == "auto") return ProgressMode::Auto;
  if (text == "bar") return ProgressMode::Bar;
  if (text == "alf") return ProgressMode::Alf;
  if (text == "none") return ProgressMode::None;
  throw_input_error(where, "unknown progress mode \"" + std::string(text) +
                               "\" (expected auto, bar, alf or none)");
}

ProgressMode resolve_progress_mode(ProgressMode mode, bool stdout_is_terminal,
                                   bool stderr_is_terminal) {
  if (mode != ProgressMode::Auto) return mode;
  if (stderr_is_terminal) return ProgressMode::Bar;
  if (!stdout_is_terminal) return ProgressMode::Alf;
  return ProgressMode::None;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--";
  char text[48];
  // Each branch rounds first and moves up when rounding reaches the next unit
  // (0.9996 s is "1.0 s", not "1000 ms").
  const long long milliseconds = std::llround(seconds * 1000.0);
  if (milliseconds < 1000) {
    std::snprintf(text, sizeof text, "%lld ms", milliseconds);
    return text;
  }
  const long long tenths = std::llround(seconds * 10.0);
  if (tenths < 600) {
    std::snprintf(text, sizeof text, "%lld.%lld s", tenths / 10, tenths % 10);
    return text;
  }
  const long long whole_seconds = std::llround(seconds);
  if (whole_seconds < 3600) {
    std::snprintf(text, sizeof text, "%lld min %02lld s", whole_seconds / 60, whole_seconds % 60);
    return text;
  }
  const long long minutes = std::llround(seconds / 60.0);
  std::snprintf(text, sizeof text, "%lld h %02lld min", minutes / 60, minutes % 60);
  return text;
}

ProgressReporter::Clock ProgressReporter::steady_clock() {
  return [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
}

ProgressReporter::ProgressReporter(ProgressMode mode, std::int64_t total_work_units,
                                   std::string label)
    : ProgressReporter(mode, total_work_units, std::move(label), std::cout, std::cerr,
                       ::isatty(STDOUT_FILENO) == 1, ::isatty(STDERR_FILENO) == 1) {}

ProgressReporter::ProgressReporter(ProgressMode mode, std::int64_t total_work_units,
                                   std::string label, std::ostream& out, std::ostream& err,
                                   bool stdout_is_terminal, bool stderr_is_terminal, Clock clock)
    : mode_(resolve_progress_mode(mode, stdout_is_terminal, stderr_is_terminal)),
      total_(total_work_units),
      label_(std::move(label)),
      out_(out),
      err_(err),
      clock_(std::move(clock)),
      start_time_(clock_()) {}

ProgressReporter::~ProgressReporter() {
  if (mode_ != ProgressMode::Bar || finished_.load()) return;
  std::lock_guard lock(print_mutex_);
  if (bar_drawn_) err_ << '\n' << std::flush;
}

int ProgressReporter::percent_of(std::int64_t done) const {
  if (total_ <= 0) return 0;
  if (done >= total_) return 100;
  return int(done * 100 / total_);
}

void ProgressReporter::advance(std::int64_t units) {
  const std::int64_t done = done_.fetch_add(units, std::memory_order_relaxed) + units;
  if (finished_.load(std::memory_order_relaxed)) return;
  switch (mode_) {
    case ProgressMode::Alf: {
      const int percent = percent_of(done);
      if (percent < 100 && percent > printed_percent_.load(std::memory_order_relaxed))
        print_alf(percent);
      break;
    }
    case ProgressMode::Bar: {
      const double now = clock_();
      if (now < next_draw_time_.load(std::memory_order_relaxed)) break;
      // A busy printer means a redraw is already on its way: skip this one.
      std::unique_lock lock(print_mutex_, std::try_to_lock);
      if (!lock.owns_lock() || finished_.load()) break;
      next_draw_time_.store(now + 0.1, std::memory_order_relaxed);
      draw_bar(done_.load(std::memory_order_relaxed), false);
      break;
    }
    case ProgressMode::Auto:
    case ProgressMode::None: break;
  }
}

void ProgressReporter::print_alf(int percent) {
  std::lock_guard lock(print_mutex_);
  // Another thread may have printed this or a higher percentage meanwhile.
  if (percent <= printed_percent_.load() || finished_.load()) return;
  printed_percent_.store(percent);
  out_ << "ALF_PROGRESS " << percent << "%\n" << std::flush;
}

void ProgressReporter::finish() {
  std::lock_guard lock(print_mutex_);
  if (finished_.exchange(true)) return;
  switch (mode_) {
    case ProgressMode::Alf:
      printed_percent_.store(100);
      out_ << "ALF_PROGRESS 100%\n" << std::flush;
      break;
    case ProgressMode::Bar:
      draw_bar(total_, true);
      err_ << '\n' << std::flush;
      break;
    case ProgressMode::Auto:
    case ProgressMode::None: break;
  }
}

void ProgressReporter::draw_bar(std::int64_t done, bool final) {
  constexpr int kWidth = 30;
  const int percent = final ? 100 : percent_of(done);
  const int filled = percent * kWidth / 100;
  const double elapsed = clock_() - start_time_;
  std::string line = "\r[" + std::string(size_t(filled), '#') +
                     std::string(size_t(kWidth - filled), '-') + "] ";
  char number[8];
  std::snprintf(number, sizeof number, "%3d%%", percent);
  line += number;
  line += " " + format_duration(elapsed) + " elapsed";
  if (!final) {
    // Linear extrapolation of the rate so far; unknown until something is done.
    const double remaining = double(std::max<std::int64_t>(total_ - done, 0));
    const double eta = done > 0 && total_ > 0 ? elapsed * remaining / double(done) : -1.0;
    line += ", ETA " + format_duration(eta);
  }
  if (!label_.empty()) line += "  " + label_;
  // Blank out what is left of a longer previous line.
  const size_t length = line.size();
  if (length < bar_line_length_) line += std::string(bar_line_length_ - length, ' ');
  bar_line_length_ = length;
  bar_drawn_ = true;
  err_ << line << std::flush;
}

}  // namespace limner
