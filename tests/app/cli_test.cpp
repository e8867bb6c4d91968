// The command line as a user meets it: exit codes, messages with locations,
// nothing written on bad input, existing files untouched, identical bytes for
// any thread count.
#include "support/command_runner.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using limner::testing::CommandResult;
using limner::testing::run_limner;
using limner::testing::run_shell;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("limner-cli-" + std::to_string(::getpid()) + "-" +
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
  std::string read(const fs::path& path) const {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path folder_;
};

const char* kSmallScene = R"({
  "render": {"width": 48, "height": 32, "spp": 2},
  "objects": [{"mesh": "builtin:sphere"}]
})";

TEST_F(Cli, HelpExitsZeroAndShowsExamples) {
  for (const char* command : {"--help", "render --help", "info --help"}) {
    const CommandResult result = run_limner(command);
    EXPECT_EQ(result.exit_code, 0) << command;
    EXPECT_NE(result.output.find("Example"), std::string::npos) << command << ": " << result.output;
  }
}

TEST_F(Cli, RendersAndSummarises) {
  const fs::path scene = file("scene.json", kSmallScene);
  const fs::path out = folder_ / "out.png";
  const CommandResult result = run_limner("render " + scene.string() + " -o " + out.string() + " --progress none");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(result.output.find("48x32"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("rays/s"), std::string::npos) << result.output;
}

TEST_F(Cli, AlfProgressLines) {
  const fs::path scene = file("scene.json", kSmallScene);
  const CommandResult result = run_limner("render " + scene.string() + " -o " + (folder_ / "a.png").string() + " --progress alf");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("ALF_PROGRESS 100%"), std::string::npos) << result.output;
}

TEST_F(Cli, IdenticalBytesForAnyThreadCount) {
  const fs::path scene = file("scene.json", kSmallScene);
  std::string first;
  for (int threads : {1, 2, 8}) {
    const fs::path out = folder_ / ("t" + std::to_string(threads) + ".exr");
    const CommandResult result = run_limner("render " + scene.string() + " -q -o " + out.string() +
                                            " --aov N,Z --threads " + std::to_string(threads));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const std::string bytes = read(out);
    if (threads == 1) first = bytes;
    else EXPECT_TRUE(bytes == first) << threads << " threads gave different bytes";
  }
}

// Bad input: exit 2, a located message, no output, an existing file untouched.
void expect_bad_input(Cli& test, const fs::path& out, const std::string& arguments, const std::string& fragment) {
  std::ofstream(out) << "precious";
  const CommandResult result = run_limner(arguments + " -o " + out.string());
  EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.output;
  EXPECT_NE(result.output.find(fragment), std::string::npos) << arguments << "\n" << result.output;
  EXPECT_NE(result.output.find("error:"), std::string::npos) << result.output;
  std::ifstream in(out);
  std::string contents;
  in >> contents;
  EXPECT_EQ(contents, "precious") << arguments;
  for (const auto& entry : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find("limner-tmp"), std::string::npos) << entry.path();
  (void)test;
}

TEST_F(Cli, BadInputExitsTwoAndWritesNothing) {
  const fs::path out = folder_ / "kept.png";
  expect_bad_input(*this, out, "render " + file("bad.json", "{\n  \"objects\": [\n    {\"mesh\": \"builtin:sphere\",}\n]}").string(),
                   "bad.json:3:");
  expect_bad_input(*this, out, "render " + file("typo.json", "{\"objects\": [{\"mesh\": \"builtin:sphere\", \"trasnform\": {}}]}").string(),
                   "did you mean 'transform'");
  expect_bad_input(*this, out, "render " + file("type.json", "{\"render\": {\"width\": \"big\"}, \"objects\": [{\"mesh\": \"builtin:sphere\"}]}").string(),
                   "type.json:1:");
  expect_bad_input(*this, out, "render " + file("range.json", "{\"render\": {\"spp\": -3}, \"objects\": [{\"mesh\": \"builtin:sphere\"}]}").string(),
                   "spp");
  expect_bad_input(*this, out, "render " + file("missing.json", "{\"objects\": [{\"mesh\": \"nowhere.obj\"}]}").string(),
                   "nowhere.obj");
  expect_bad_input(*this, out, "render " + file("garbage.obj", "this is not a mesh\x01\x02").string(), "garbage.obj");
  expect_bad_input(*this, out, "render " + file("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n").string(), "nan.obj");
  expect_bad_input(*this, out, "render " + file("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n").string(), "flat.obj");
  expect_bad_input(*this, out, "render --set render.widht=5", "did you mean");
  expect_bad_input(*this, out, "render --set render.width=zero", "--set render.width=zero");
  expect_bad_input(*this, out, "render --size 10by10", "--size");
  expect_bad_input(*this, out, "render --look watercolour", "watercolour");
  expect_bad_input(*this, out, "render --aov N", "exr");
  expect_bad_input(*this, out, "render no-such-scene.json", "no-such-scene.json");
  expect_bad_input(*this, out, "render --frobnicate", "frobnicate");
}

TEST_F(Cli, UnwritableOutputIsBadInput) {
  const fs::path blocker = file("a-file", "x");
  const CommandResult result = run_limner("render -o " + (blocker / "out.png").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  const CommandResult extension = run_limner("render -o " + (folder_ / "out.bmpx").string());
  EXPECT_EQ(extension.exit_code, 2) << extension.output;
  EXPECT_FALSE(fs::exists(folder_ / "out.bmpx"));
}

TEST_F(Cli, InfoListsTheScene) {
  const CommandResult result = run_limner("info");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("teapot"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("triangles"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("directional"), std::string::npos) << result.output;
  // At its own 640x480 the demo is rendered at the level it asks for, so info says nothing more.
  EXPECT_EQ(result.output.find("rendered at level"), std::string::npos) << result.output;
}

TEST_F(Cli, InfoSaysWhenTheImageSizeLowersTheSubdivision) {
  // 64x48 pixels show the teapot's level-1 triangles at under a pixel (render/screen_dicing.h).
  const CommandResult result = run_limner("info --set render.width=64 --set render.height=48");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("subdivision 2 (rendered at level 1"), std::string::npos) << result.output;
}

}  // namespace
