// Progress of a long job (a frame's tiles, a sequence's frames), reported as
// a bar with ETA on a terminal or as "ALF_PROGRESS NN%" lines, the format
// Pixar's Tractor/Alfred and common Deadline plugins parse from stdout.
#pragma once

#include "core/error.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <iostream>
#include <mutex>
#include <string>
#include <string_view>

namespace limner {

enum class ProgressMode { Auto, Bar, Alf, None };

// "auto", "bar", "alf" or "none"; anything else is a BadInput error at `where`.
ProgressMode parse_progress_mode(std::string_view text, const SourceLocation& where);

// Auto becomes Bar when stderr is a terminal (someone is watching), else Alf
// when stdout is not a terminal either (a farm or a pipe is reading), else
// None (stdout on a terminal, stderr redirected: nobody wants ALF lines on
// screen or a bar in a log). Other modes are returned as they are.
ProgressMode resolve_progress_mode(ProgressMode mode, bool stdout_is_terminal,
                                   bool stderr_is_terminal);

// "850 ms", "12.3 s", "2 min 05 s", "1 h 02 min"; "--" for a negative or
// non-finite value (an ETA not known yet).
std::string format_duration(double seconds);

class ProgressReporter {
 public:
  // Seconds since any fixed origin; injectable so tests do not depend on time.
  using Clock = std::function<double()>;
  static Clock steady_clock();

  // Reports to std::cout / std::cerr, asking the system whether they are terminals.
  ProgressReporter(ProgressMode mode, std::int64_t total_work_units, std::string label);
  ProgressReporter(ProgressMode mode, std::int64_t total_work_units, std::string label,
                   std::ostream& out, std::ostream& err, bool stdout_is_terminal,
                   bool stderr_is_terminal, Clock clock = steady_clock());
  // Ends an unfinished bar's line (without claiming 100%) so the shell prompt
  // or an error message starts on a new line.
  ~ProgressReporter();

  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // Records `units` more units done. Safe to call from any thread; cheap when
  // nothing is printed. The bar redraws at most 10 times a second; an ALF line
  // is printed only when the whole percentage rises, from 1% to 99% (100% is
  // left to finish(), so it means the job is really done).
  void advance(std::int64_t units = 1);
  // Prints the final state once: the bar at 100% and a newline, or
  // "ALF_PROGRESS 100%". Later calls do nothing.
  void finish();

  ProgressMode mode() const { return mode_; }  // resolved: never Auto
  std::int64_t done() const { return done_.load(std::memory_order_relaxed); }

 private:
  int percent_of(std::int64_t done) const;
  void print_alf(int percent);
  void draw_bar(std::int64_t done, bool final);

  ProgressMode mode_;
  std::int64_t total_;
  std::string label_;
  std::ostream& out_;
  std::ostream& err_;
  Clock clock_;
  double start_time_;

  std::atomic<std::int64_t> done_{0};
  std::atomic<int> printed_percent_{0};  // ALF: last percentage printed (0: none yet)
  std::atomic<double> next_draw_time_{0.0};  // bar: earliest time of the next redraw
  std::atomic<bool> finished_{false};
  std::mutex print_mutex_;  // one thread prints at a time
  size_t bar_line_length_ = 0;  // guarded by print_mutex_
  bool bar_drawn_ = false;      // guarded by print_mutex_
};

}  // namespace limner
