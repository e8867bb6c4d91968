// Issue 17's bad-input campaign as regression tests, through the limner
// binary as a user meets it: each case exits with its code (2 for bad input),
// prints a message that names the place, writes nothing, and neither crashes
// nor hangs (every command runs under `timeout`, whose exit 124 would show a hang).
#include "support/command_runner.h"
#include "support/gltf_builder.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

using limner::testing::CommandResult;
using limner::testing::limner_binary;
using limner::testing::run_shell;

const char* kSmallScene = R"({
  "render": {"width": 24, "height": 16, "spp": 1},
  "objects": [{"mesh": "builtin:sphere"}]
})";

class BadInputCampaign : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("limner-campaign-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path file(const std::string& name, const std::string& contents) const {
    const fs::path path = folder_ / name;
    std::ofstream(path) << contents;
    return path;
  }
  // limner with a time limit: a hang is exit 124, a crash is a signal (−1 from run_shell).
  CommandResult limner(const std::string& arguments, int seconds = 60) const {
    return run_shell("timeout -s KILL " + std::to_string(seconds) + " " + limner_binary() + " " + arguments);
  }
  // `limner render ARGUMENTS -o out.png` and expects a refusal: exit 2, `fragment` in
  // the message, no file written in the folder but the scene's own.
  void expect_refused(const std::string& arguments, const std::string& fragment) const {
    const size_t files_before = count_files();
    const CommandResult result = limner("render " + arguments + " -o " + (folder_ / "out.png").string() + " --progress none");
    EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.output;
    EXPECT_NE(result.output.find("error"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find(fragment), std::string::npos) << arguments << "\n" << result.output;
    EXPECT_EQ(count_files(), files_before) << arguments << " wrote something";
  }
  size_t count_files() const {
    size_t count = 0;
    for ([[maybe_unused]] const auto& entry : fs::recursive_directory_iterator(folder_)) ++count;
    return count;
  }
  fs::path folder_;
};

// ---- numbers at the boundary ---------------------------------------------

TEST_F(BadInputCampaign, HugeButFiniteCoordinatesAreLocatedErrorsNotEmbreeAborts) {
  const std::string objects = R"("objects": [{"mesh": "builtin:sphere"}])";
  const fs::path far_camera = file("far.json", R"({"camera": {"position": [0, 0, 1e19], "look_at": [0, 0, 0]}, )" + objects + "}");
  expect_refused(far_camera.string(), "far.json:1:2: error: the camera lies 1e+19 from the origin; limner traces scenes "
                                     "whose coordinates lie within ±1e12");
  const fs::path huge_ortho = file("ortho.json", R"({"camera": {"type": "orthographic", "height": 1e30, "position": [0, 0, 5]}, )" + objects + "}");
  expect_refused(huge_ortho.string(), "orthographic");
  const fs::path extreme = file("extreme.json", R"({"camera": {"position": [-3e38, 3e38, 3e38], "look_at": [0, 0, 0]}, )" + objects + "}");
  expect_refused(extreme.string(), "within ±1e12");
  const fs::path far_object = file("object.json", R"({"objects": [{"mesh": "builtin:sphere", "transform": {"translate": [1.8e19, 0, 0]}}]})");
  expect_refused(far_object.string(), "object 'sphere' reaches");
  const fs::path far_light = file("light.json", R"({"lights": [{"type": "point", "position": [0, 1e13, 0]}], )" + objects + "}");
  expect_refused(far_light.string(), "light");
}

TEST_F(BadInputCampaign, AGltfNodeFarAwayIsRefused) {
  limner::testing::GltfBuilder gltf;
  const int positions = gltf.add_vec3({1, 0, 0, 0, 1, 0, 0, 0, 1});
  gltf.set_scene({gltf.add_node({{"mesh", gltf.add_mesh("tri", {{"attributes", {{"POSITION", positions}}}})},
                                 {"translation", {1.8e19, 0, 0}}})});
  expect_refused(gltf.write_gltf(folder_ / "far.gltf").string(), "within ±1e12");
}

TEST_F(BadInputCampaign, IntegerKeysRefuseFractionsAndStrings) {
  expect_refused(file("string.json", R"({"render": {"width": "32"}, "objects": [{"mesh": "builtin:sphere"}]})").string(),
                 "width must be an integer");
  expect_refused(file("fraction.json", R"({"render": {"width": 1.5}, "objects": [{"mesh": "builtin:sphere"}]})").string(),
                 "width must be an integer");
  const fs::path scene = file("scene.json", kSmallScene);
  expect_refused(scene.string() + " --set render.width=1.5", "width must be an integer");
  expect_refused(scene.string() + " --set 'render.height=\"32\"'", "height must be an integer");
}

TEST_F(BadInputCampaign, CommandLineNumbersAreCheckedWithTheirRange) {
  const fs::path scene = file("scene.json", kSmallScene);
  expect_refused(scene.string() + " --spp 99999999999", "--spp: must be a whole number from 1 to 2147483647");
  expect_refused(scene.string() + " --spp 1.5", "--spp: must be a whole number");
  expect_refused(scene.string() + " --threads 65537", "--threads: must be a whole number from 0 to 1024");
  expect_refused(scene.string() + " --threads -1", "--threads");
  expect_refused(scene.string() + " --size 99999999999x10", "--size must be WIDTHxHEIGHT");
  expect_refused(scene.string() + " --frames ''", "frame list '': it is empty");
}

TEST_F(BadInputCampaign, ThreadCountsUpToTheLimitRender) {
  const fs::path scene = file("scene.json", kSmallScene);
  const CommandResult result = limner("render " + scene.string() + " --threads 1024 -o " + (folder_ / "a.png").string() + " -q");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(folder_ / "a.png"));
}

TEST_F(BadInputCampaign, KeyFramesBeyondTheFrameRangeAreRefusedReadably) {
  for (const char* frame : {"1e308", "-1e308"}) {
    const fs::path scene = file("keys.json", std::string(R"({"objects": [{"mesh": "builtin:sphere"}],
      "animation": {"tracks": [{"path": "render.spp", "keys": [[)") + frame + R"(, 1], [1e308, 2]]}]}})");
    expect_refused(scene.string(), "a key's frame must lie within ±1e9");
  }
}

TEST_F(BadInputCampaign, SubdivisionBeyondTheMemoryBudgetNamesTheLevelAndTheEstimate) {
  const fs::path scene = file("deep.json", R"({"objects": [{"mesh": "builtin:teapot",
      "subdivision": 6}]})");
  expect_refused(scene.string(), "deep.json:2:7: error: subdivision level 6 of 'teapot'");
}

// ---- files that are not what they claim ---------------------------------

TEST_F(BadInputCampaign, AFifoIsRefusedNotReadForever) {
  const fs::path fifo = folder_ / "scene.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(fifo.string(), "not a regular file");
  const fs::path gltf_fifo = folder_ / "model.gltf";
  ASSERT_EQ(::mkfifo(gltf_fifo.c_str(), 0600), 0);
  expect_refused(gltf_fifo.string(), "not a regular file");
  const fs::path importer = file("imports.json", R"({"import": "model.gltf"})");
  expect_refused(importer.string(), "not a regular file");
}

TEST_F(BadInputCampaign, AGltfNestedTwentyThousandDeepIsRefusedBeforeTinygltf) {
  std::string extras;
  for (int i = 0; i < 20000; ++i) extras += "[";
  for (int i = 0; i < 20000; ++i) extras += "]";
  const fs::path deep = file("deep.gltf", R"({"asset": {"version": "2.0", "extras": )" + extras + "}}");
  expect_refused(deep.string(), "nests arrays or objects more than 512 deep");
}

// ---- output names ---------------------------------------------------------

TEST_F(BadInputCampaign, ALongFrameNumberRunNamesEveryFrameApart) {
  const fs::path scene = file("scene.json", kSmallScene);
  const std::string hashes(40, '#');
  const CommandResult result =
      limner("render " + scene.string() + " --frames 1-2 -q -o " + (folder_ / ("f." + hashes + ".png")).string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(folder_ / ("f." + std::string(39, '0') + "1.png")));
  EXPECT_TRUE(fs::exists(folder_ / ("f." + std::string(39, '0') + "2.png")));
}

// ---- signals ----------------------------------------------------------------

// A sequence slow enough to be caught mid-frame: 24 frames of 320×240 at 64 spp.
const char* kSlowScene = R"({
  "render": {"width": 320, "height": 240, "spp": 64},
  "objects": [{"mesh": "builtin:teapot", "subdivision": 1}]
})";

bool temporaries_in(const fs::path& folder) {
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename().string().find(".limner-tmp-") != std::string::npos) return true;
  return false;
}

// Starts limner in the background, waits for its first frame, sends `signal`
// and returns the exit status as the shell reports it (128 + N for a death by signal N).
int interrupt_sequence(const fs::path& scene, const fs::path& frames, int signal) {
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string pattern = (frames / "f.####.png").string();
    ::execl(limner_binary().c_str(), "limner", "render", scene.c_str(), "--frames", "1-24", "-q", "-o", pattern.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(frames / "f.0001.png") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // well into the next frame
  ::kill(child, signal);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST_F(BadInputCampaign, SigintAndSigtermStopASequenceCleanly) {
  const fs::path scene = file("slow.json", kSlowScene);
  for (const int signal : {SIGINT, SIGTERM}) {
    const fs::path frames = folder_ / ("frames-" + std::to_string(signal));
    fs::create_directories(frames);
    EXPECT_EQ(interrupt_sequence(scene, frames, signal), 128 + signal);
    EXPECT_TRUE(fs::exists(frames / "f.0001.png"));
    EXPECT_FALSE(fs::exists(frames / "f.0024.png")) << "the signal came too late to test anything";
    EXPECT_FALSE(temporaries_in(frames)) << "signal " << signal;
  }
}

// A phase that takes tens of seconds before the first tile: a teapot at
// subdivision level 4 (1.6 million triangles) prepared for the watercolor look
// (curvature, direction field, streamlines, LIC textures, BVH): 70 s on this
// two-core machine, about 0.8 GB. Behind it, a frame of hours (65536 spp).
// (dicing_rate 0: the whole level 4, which a 64x48 image would not need.)
const char* kSlowPreparation = R"({
  "render": {"width": 64, "height": 48, "spp": 65536, "dicing_rate": 0},
  "objects": [{"mesh": "builtin:teapot", "subdivision": 4, "style": "wash"}],
  "styles": {"wash": {"look": "watercolor"}}
})";

// A frame of hours on a light scene: the time is all in the tile loop.
const char* kLongFrame = R"({
  "render": {"width": 320, "height": 240, "spp": 65536},
  "objects": [{"mesh": "builtin:sphere"}]
})";

struct Interrupted {
  int status = -1;               // as the shell reports it: 128 + N for a death by signal N
  double seconds_to_exit = 0.0;  // from the signal to the exit
};

// Runs `limner ARGUMENTS` with TMPDIR=`temporary`, sends `signal` after
// `delay` and waits for it to exit (SIGKILL after 120 s, which fails the test's checks).
Interrupted interrupt_after(const std::vector<std::string>& arguments, std::chrono::milliseconds delay, int signal,
                            const fs::path& temporary) {
  const pid_t child = ::fork();
  if (child == 0) {
    ::setenv("TMPDIR", temporary.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>("limner")};
    for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    ::execv(limner_binary().c_str(), argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  ::kill(child, signal);
  const auto sent = std::chrono::steady_clock::now();
  Interrupted result;
  int status = 0;
  while (::waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - sent > std::chrono::seconds(120)) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  result.seconds_to_exit = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

// Ctrl-C and SIGTERM stop the slow phases too, not only the tile loop: each
// polls the stop request between pieces of work of milliseconds (OpenSubdiv's
// refinement, one call, is the coarsest), so the process exits with 130/143
// seconds after the signal instead of after the phase, and writes nothing.
// (The bound is generous, for a loaded machine and the sanitizer build; the
// work left when the signal comes is tens of seconds to hours.)
TEST_F(BadInputCampaign, SignalsStopTheSlowPhasesBeforeTheFirstTile) {
  const fs::path preparation = file("prepare.json", kSlowPreparation);
  const fs::path frame = file("frame.json", kLongFrame);
  struct Case {
    fs::path scene;
    int signal;
  };
  for (const Case& c : {Case{preparation, SIGINT}, Case{preparation, SIGTERM}, Case{frame, SIGINT}}) {
    const fs::path out = folder_ / ("out-" + std::to_string(c.signal) + "-" + c.scene.stem().string());
    fs::create_directories(out);
    const Interrupted stopped = interrupt_after({"render", c.scene.string(), "-q", "-o", (out / "f.png").string()},
                                               std::chrono::milliseconds(1500), c.signal, out);
    EXPECT_EQ(stopped.status, 128 + c.signal) << c.scene;
    EXPECT_LT(stopped.seconds_to_exit, 30.0) << c.scene;
    EXPECT_TRUE(fs::is_empty(out)) << c.scene << ": something was written";
  }
}

// `limner serve` stops on a signal during its first load and preparation as well.
TEST_F(BadInputCampaign, ServeStopsDuringItsFirstPreparation) {
  const fs::path scene = file("prepare.json", kSlowPreparation);
  const fs::path temporary = folder_ / "tmp";
  fs::create_directories(temporary);
  const Interrupted stopped =
      interrupt_after({"serve", scene.string(), "--port", "0", "--quiet"}, std::chrono::milliseconds(1500), SIGTERM, temporary);
  EXPECT_EQ(stopped.status, 128 + SIGTERM);
  EXPECT_LT(stopped.seconds_to_exit, 30.0);
  EXPECT_TRUE(fs::is_empty(temporary));
}

// Once serving, the first SIGINT stops `limner serve` cleanly: it closes its
// socket and exits 0 (the server's normal end), within seconds.
TEST_F(BadInputCampaign, ServeStopsOnASignalWhileServing) {
  const fs::path scene = file("scene.json", kSmallScene);
  int pipe_ends[2];
  ASSERT_EQ(::pipe(pipe_ends), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(pipe_ends[1], STDOUT_FILENO);
    ::close(pipe_ends[0]);
    ::execl(limner_binary().c_str(), "limner", "serve", scene.c_str(), "--port", "0", "--quiet",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(pipe_ends[1]);
  // The URL line comes once the server listens.
  std::string printed;
  char buffer[256];
  ssize_t count;
  while (printed.find("serving") == std::string::npos && (count = ::read(pipe_ends[0], buffer, sizeof buffer)) > 0)
    printed.append(buffer, size_t(count));
  ::close(pipe_ends[0]);
  ASSERT_NE(printed.find("serving"), std::string::npos) << printed;
  ::kill(child, SIGINT);
  const auto sent = std::chrono::steady_clock::now();
  int status = 0;
  while (::waitpid(child, &status, WNOHANG) == 0 && std::chrono::steady_clock::now() - sent < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (std::chrono::steady_clock::now() - sent >= std::chrono::seconds(60)) {
    ::kill(child, SIGKILL);
    ::waitpid(child, &status, 0);
    FAIL() << "limner serve was still running 60 s after SIGINT";
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

TEST_F(BadInputCampaign, AResumedSequenceRemovesTheTemporariesOfDeadRunsOnly) {
  const fs::path scene = file("scene.json", kSmallScene);
  const fs::path frames = folder_ / "frames";
  fs::create_directories(frames);
  // What kill -9 leaves: a temporary of frame 2 owned by a process that is gone.
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const fs::path stale = frames / (".f.0002.limner-tmp-" + std::to_string(gone) + "-0.png");
  const fs::path live = frames / (".f.0003.limner-tmp-" + std::to_string(::getpid()) + "-0.png");  // this process runs
  const fs::path foreign = frames / (".g.0002.limner-tmp-" + std::to_string(gone) + "-0.png");    // another pattern
  for (const fs::path& path : {stale, live, foreign}) std::ofstream(path) << "partial";
  const CommandResult result =
      limner("render " + scene.string() + " --frames 1-3 --skip-existing -o " + (frames / "f.####.png").string() +
             " --progress none");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(foreign));
  EXPECT_NE(result.output.find("removed 1 temporary file"), std::string::npos) << result.output;
  for (const char* name : {"f.0001.png", "f.0002.png", "f.0003.png"}) EXPECT_TRUE(fs::exists(frames / name)) << name;
}

}  // namespace
