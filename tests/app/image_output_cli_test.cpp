// The limner binary's image output: JPEG from the command line, and a write
// that fails half-way (a file size limit, as on a full disk) exits 1, keeps
// the old file and leaves no temporary; --version.
#include "io/image_reader.h"
#include "support/command_runner.h"
#include "support/image_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace limner {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_limner;
using testing::run_shell;

class ImageOutputCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / ("limner-output-cli-" + std::to_string(::getpid()) + "-" + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(folder_, ignored);
  }
  std::string at(const std::string& name) const { return (folder_ / name).string(); }
  // A phong cube on a coloured background: quick to prepare, unlike the demo's watercolor teapot.
  std::string cube_scene() const {
    std::ofstream(folder_ / "cube.json") << R"({"render": {"spp": 1, "background": "#3366cc"},
        "camera": {"position": [0, 0, 12], "look_at": [0, 0, 0]},
        "objects": [{"mesh": "builtin:cube", "style": "plain"}], "styles": {"plain": {"look": "phong"}}})";
    return at("cube.json");
  }
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_)) names.insert(entry.path().filename());
    return names;
  }
  fs::path folder_;
};

TEST_F(ImageOutputCli, RendersJpegOverTheBackground) {
  const CommandResult result = run_limner("render " + cube_scene() + " --size 48x36 -q -o " + at("shot.jpg"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const DecodedImage image = read_image_file(folder_ / "shot.jpg", {});
  EXPECT_EQ(image.width, 48);
  EXPECT_EQ(image.height, 36);
  EXPECT_EQ(image.channels, 3);
  // The corner sees no object: the background colour (#3366cc), not black.
  EXPECT_NEAR(image.at(0, 0, 0), 0x33 / 255.0f, 3 / 255.0f);
  EXPECT_NEAR(image.at(0, 0, 1), 0x66 / 255.0f, 3 / 255.0f);
  EXPECT_NEAR(image.at(0, 0, 2), 0xcc / 255.0f, 3 / 255.0f);
  EXPECT_NE(image.metadata.at("limner:scene").find("cube.json"), std::string::npos);
}

// bash's `ulimit -f` (1024-byte blocks) caps at 1 KiB the files the process may write;
// `trap "" XFSZ` makes the kernel fail the write (EFBIG) instead of killing
// the process, so the failure is limner's to report, as on a full disk.
TEST_F(ImageOutputCli, AWriteThatFailsHalfWayExitsOneAndKeepsTheOldFile) {
  const std::string scene = cube_scene();
  for (const char* name : {"frame.png", "frame.exr", "frame.tif", "frame.jpg"}) {
    const std::string path = at(name);
    ASSERT_EQ(run_limner("render " + scene + " --size 32x24 -q -o " + path).exit_code, 0);
    const std::string good = testing::file_bytes(path);
    const std::string aovs = std::string(name) == "frame.exr" ? " --aov N,Z,P" : "";
    const CommandResult result = run_shell("bash -c 'ulimit -f 1; trap \"\" XFSZ; exec " + testing::limner_binary() +
                                           " render " + scene + " --size 640x480 -o " + path + aovs + "'");
    EXPECT_EQ(result.exit_code, 1) << name << ": " << result.output;
    EXPECT_NE(result.output.find("cannot write"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("File too large"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("wrote"), std::string::npos) << result.output;
    EXPECT_TRUE(testing::file_bytes(path) == good) << name << ": the old frame must stay";
  }
  EXPECT_EQ(files(), (std::set<std::string>{"cube.json", "frame.png", "frame.exr", "frame.tif", "frame.jpg"}));
}

TEST(VersionFlag, PrintsTheVersionFast) {
  const CommandResult result = run_limner("--version");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output.rfind("limner ", 0), 0u) << result.output;
}

}  // namespace
}  // namespace limner
