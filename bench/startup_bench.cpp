// make bench: how long the limner process takes for the commands that do not
// render (--version, --help, info, paints, an error on bad input) and for a
// 64×64 render of the demo, each run RUNS times as a new process (output to
// /dev/null); wall-time medians and minima, and the median CPU time (user +
// system, which a loaded machine inflates much less than wall time).
// Baseline in the same run: /bin/true started the same way (what any process
// costs here). The 64×64 renders: a phong cube (process, load, render, write)
// and the demo (adds the watercolor teapot's preparation). Targets (issue 16): ≤ 50 ms for
// the commands that do not render, ≤ 150 ms for the 64×64 render.
//
//   limner_bench_startup_bench [LIMNER [OTHER_LIMNER]] [--runs N]
// LIMNER defaults to the limner next to this program; with OTHER_LIMNER (an
// older build, say) both are measured, interleaved, and their ratio printed.
#include "bench_timing.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using limner::bench::Clock;

struct Command {
  std::string label;
  std::vector<std::string> arguments;
  int expected_exit;
  double target_ms;
};

struct Times {
  std::vector<double> wall, cpu;  // ms; cpu = the child's user + system time
};

// Runs `program arguments…` with stdin, stdout and stderr on /dev/null; returns
// its exit code (−1 if it did not exit normally) and adds its times.
int run_once(const std::string& program, const std::vector<std::string>& arguments, Times& times) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  for (int descriptor : {0, 1, 2})
    posix_spawn_file_actions_addopen(&actions, descriptor, "/dev/null", descriptor == 0 ? O_RDONLY : O_WRONLY, 0);
  const auto start = Clock::now();
  pid_t child = 0;
  const int spawned = posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  times.wall.push_back(1e3 * limner::bench::seconds_since(start));
  auto ms = [](const timeval& t) { return 1e3 * double(t.tv_sec) + 1e-3 * double(t.tv_usec); };
  times.cpu.push_back(ms(usage.ru_utime) + ms(usage.ru_stime));
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> binaries;
  int runs = 11;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else binaries.push_back(argument);
  }
  if (binaries.empty()) binaries.push_back((fs::path(argv[0]).parent_path() / "limner").string());
  for (const std::string& binary : binaries)
    if (access(binary.c_str(), X_OK) != 0) {
      std::fprintf(stderr, "limner_bench_startup_bench: %s is not an executable\n", binary.c_str());
      return 1;
    }

  const fs::path folder = fs::temp_directory_path() / ("limner-bench-startup-" + std::to_string(getpid()));
  fs::create_directories(folder);
  std::ofstream(folder / "bad.json") << R"({"render": {"widht": 64}, "objects": [{"mesh": "builtin:cube"}]})";
  std::ofstream(folder / "cube.json") << R"({"render": {"spp": 4}, "objects": [{"mesh": "builtin:cube", "style": "p"}],
                                            "styles": {"p": {"look": "phong"}}})";
  const std::string bad = (folder / "bad.json").string(), cube = (folder / "cube.json").string(),
                    out = (folder / "out.png").string();
  const std::vector<Command> commands = {
      {"--version", {"--version"}, 0, 50},
      {"--help", {"--help"}, 0, 50},
      {"info (demo)", {"info"}, 0, 50},
      {"paints", {"paints"}, 0, 50},
      {"bad input (exit 2)", {"render", bad, "-o", out}, 2, 50},
      {"render 64x64 cube", {"render", cube, "--size", "64x64", "-q", "-o", out}, 0, 150},
      {"render 64x64 demo", {"render", "--size", "64x64", "-q", "-o", out}, 0, 150},
  };

  // Interleaved: run r of every command and binary before run r + 1, so a
  // change in the machine's load touches all of them alike.
  std::vector<std::vector<Times>> times(binaries.size(), std::vector<Times>(commands.size()));
  std::vector<std::vector<bool>> as_expected(binaries.size(), std::vector<bool>(commands.size(), true));
  Times true_times;
  for (int run = 0; run <= runs; ++run) {  // run 0 warms the page cache and is not counted
    Times ignored;
    run_once("/bin/true", {}, run == 0 ? ignored : true_times);
    for (size_t b = 0; b < binaries.size(); ++b)
      for (size_t c = 0; c < commands.size(); ++c) {
        const int code = run_once(binaries[b], commands[c].arguments, run == 0 ? ignored : times[b][c]);
        if (code != commands[c].expected_exit) as_expected[b][c] = false;
      }
  }
  fs::remove_all(folder);

  auto minimum = [](const std::vector<double>& values) { return *std::min_element(values.begin(), values.end()); };
  using limner::bench::median;
  std::printf("start-up: %d runs each as a new process; wall ms median (min), and CPU ms (user + system) median\n", runs);
  std::printf("baseline /bin/true: wall %.1f (%.1f), CPU %.1f\n", median(true_times.wall), minimum(true_times.wall),
              median(true_times.cpu));
  for (size_t b = 0; b < binaries.size(); ++b) std::printf("[%zu] %s\n", b, binaries[b].c_str());
  std::printf("%-20s", "command");
  for (size_t b = 0; b < binaries.size(); ++b)
    std::printf("  %24s", ("[" + std::to_string(b) + "] wall (min) / CPU").c_str());
  if (binaries.size() == 2) std::printf("  %13s", "wall, CPU [1]/[0]");
  std::printf("  target (wall)\n");
  bool all_met = true;
  for (size_t c = 0; c < commands.size(); ++c) {
    std::printf("%-20s", commands[c].label.c_str());
    for (size_t b = 0; b < binaries.size(); ++b) {
      char cell[96];
      std::snprintf(cell, sizeof cell, "%.1f (%.1f) / %.1f%s", median(times[b][c].wall), minimum(times[b][c].wall),
                    median(times[b][c].cpu), as_expected[b][c] ? "" : " !exit");
      std::printf("  %24s", cell);
    }
    if (binaries.size() == 2)
      std::printf("  %6.1fx %5.1fx", median(times[1][c].wall) / median(times[0][c].wall),
                  median(times[1][c].cpu) / std::max(0.1, median(times[0][c].cpu)));
    const bool met = median(times[0][c].wall) <= commands[c].target_ms && as_expected[0][c];
    all_met = all_met && met;
    std::printf("  <= %.0f %s\n", commands[c].target_ms, met ? "met" : "MISSED");
  }
  std::printf("%s\n", all_met ? "all start-up targets met by [0]" : "some start-up targets missed by [0]");
  return 0;
}
