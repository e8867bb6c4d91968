#include "io/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

namespace limner {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string alf_line(int percent) { return "ALF_PROGRESS " + std::to_string(percent) + "%"; }

TEST(ProgressMode, ParsesTheFourModes) {
  EXPECT_EQ(parse_progress_mode("auto", {}), ProgressMode::Auto);
  EXPECT_EQ(parse_progress_mode("bar", {}), ProgressMode::Bar);
  EXPECT_EQ(parse_progress_mode("alf", {}), ProgressMode::Alf);
  EXPECT_EQ(parse_progress_mode("none", {}), ProgressMode::None);
  try {
    parse_progress_mode("loud", SourceLocation{"--progress", 0, 0, {}});
    FAIL() << "accepted an unknown mode";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_EQ(error.where().file, "--progress");
    EXPECT_NE(error.message().find("\"loud\""), std::string::npos) << error.message();
    EXPECT_NE(error.message().find("alf"), std::string::npos) << error.message();
  }
}

TEST(ProgressMode, AutoPicksBarForATerminalAndAlfForAFarm) {
  // (stdout is a terminal, stderr is a terminal)
  EXPECT_EQ(resolve_progress_mode(ProgressMode::Auto, true, true), ProgressMode::Bar);
  EXPECT_EQ(resolve_progress_mode(ProgressMode::Auto, false, true), ProgressMode::Bar);
  EXPECT_EQ(resolve_progress_mode(ProgressMode::Auto, false, false), ProgressMode::Alf);
  EXPECT_EQ(resolve_progress_mode(ProgressMode::Auto, true, false), ProgressMode::None);
  EXPECT_EQ(resolve_progress_mode(ProgressMode::Alf, true, true), ProgressMode::Alf);
  EXPECT_EQ(resolve_progress_mode(ProgressMode::None, false, true), ProgressMode::None);
}

TEST(FormatDuration, UsesTheUnitThatFits) {
  EXPECT_EQ(format_duration(0.0), "0 ms");
  EXPECT_EQ(format_duration(0.85), "850 ms");
  EXPECT_EQ(format_duration(0.9996), "1.0 s");  // rounding carries into the next unit
  EXPECT_EQ(format_duration(12.34), "12.3 s");
  EXPECT_EQ(format_duration(59.97), "1 min 00 s");
  EXPECT_EQ(format_duration(125.0), "2 min 05 s");
  EXPECT_EQ(format_duration(3725.0), "1 h 02 min");
  EXPECT_EQ(format_duration(-1.0), "--");
  EXPECT_EQ(format_duration(std::numeric_limits<double>::infinity()), "--");
}

TEST(ProgressReporter, AlfPrintsEachPercentOnceAndEndsWith100) {
  std::ostringstream out, err;
  ProgressReporter progress(ProgressMode::Alf, 200, "frame 1", out, err, false, false);
  for (int i = 0; i < 200; ++i) progress.advance();
  progress.finish();
  progress.finish();  // a second finish prints nothing
  std::vector<std::string> expected;
  for (int percent = 1; percent <= 100; ++percent) expected.push_back(alf_line(percent));
  EXPECT_EQ(lines_of(out.str()), expected);
  EXPECT_EQ(err.str(), "");
}

TEST(ProgressReporter, AlfSkipsPercentagesJumpedOver) {
  std::ostringstream out, err;
  ProgressReporter progress(ProgressMode::Alf, 10, "", out, err, true, true);
  progress.advance(3);
  progress.advance(3);
  progress.advance(3);
  progress.advance(1);  // 100% is left to finish()
  EXPECT_EQ(lines_of(out.str()), (std::vector<std::string>{alf_line(30), alf_line(60), alf_line(90)}));
  progress.finish();
  EXPECT_EQ(lines_of(out.str()),
            (std::vector<std::string>{alf_line(30), alf_line(60), alf_line(90), alf_line(100)}));
}

TEST(ProgressReporter, AlfFromManyThreadsIsWellFormedAndIncreasing) {
  std::ostringstream out, err;
  constexpr int kThreads = 8, kUnitsPerThread = 2000;
  ProgressReporter progress(ProgressMode::Alf, kThreads * kUnitsPerThread, "", out, err, false,
                            false);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < kUnitsPerThread; ++i) progress.advance();
    });
  for (auto& thread : threads) thread.join();
  progress.finish();
  EXPECT_EQ(progress.done(), kThreads * kUnitsPerThread);

  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_FALSE(lines.empty());
  const std::regex alf(R"(ALF_PROGRESS (\d{1,3})%)");
  int previous = 0;
  for (const std::string& line : lines) {
    std::smatch match;
    ASSERT_TRUE(std::regex_match(line, match, alf)) << "malformed line: " << line;
    const int percent = std::stoi(match[1]);
    EXPECT_GT(percent, previous) << "not increasing at " << line;
    previous = percent;
  }
  EXPECT_EQ(lines.back(), alf_line(100));
  EXPECT_EQ(std::count(lines.begin(), lines.end(), alf_line(100)), 1);
}

TEST(ProgressReporter, NonePrintsNothing) {
  std::ostringstream out, err;
  ProgressReporter progress(ProgressMode::None, 10, "frame", out, err, true, true);
  for (int i = 0; i < 10; ++i) progress.advance();
  progress.finish();
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(err.str(), "");
}

TEST(ProgressReporter, BarShowsPercentElapsedAndEtaAtMostTenTimesASecond) {
  std::ostringstream out, err;
  double now = 100.0;
  ProgressReporter progress(ProgressMode::Bar, 4, "frame 7", out, err, false, true,
                            [&now] { return now; });
  now = 101.0;
  progress.advance();  // 1 of 4 in 1 s: 3 s to go at that rate
  const std::string first = err.str();
  EXPECT_EQ(first.front(), '\r');
  EXPECT_NE(first.find(" 25% "), std::string::npos) << first;
  EXPECT_NE(first.find("1.0 s elapsed, ETA 3.0 s"), std::string::npos) << first;
  EXPECT_NE(first.find("frame 7"), std::string::npos) << first;

  now = 101.05;
  progress.advance();  // within 0.1 s of the last draw: no redraw
  EXPECT_EQ(err.str(), first);

  now = 102.0;
  progress.advance();  // 3 of 4 in 2 s
  const std::string second = err.str().substr(first.size());
  EXPECT_NE(second.find(" 75% "), std::string::npos) << second;
  EXPECT_NE(second.find("ETA 667 ms"), std::string::npos) << second;

  now = 104.0;
  progress.finish();
  const std::string last = err.str().substr(err.str().rfind('\r'));
  EXPECT_NE(last.find("[" + std::string(30, '#') + "] 100% 4.0 s elapsed"), std::string::npos)
      << last;
  EXPECT_EQ(last.back(), '\n');
  EXPECT_EQ(out.str(), "");
}

TEST(ProgressReporter, AnUnfinishedBarEndsItsLineWithoutClaimingCompletion) {
  std::ostringstream out, err;
  {
    double now = 0.0;
    ProgressReporter progress(ProgressMode::Bar, 4, "", out, err, true, true,
                              [&now] { return now; });
    now = 1.0;
    progress.advance();
  }
  EXPECT_EQ(err.str().back(), '\n');
  EXPECT_EQ(err.str().find("100%"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace limner
