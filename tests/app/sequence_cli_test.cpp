// Frame sequences, farm chunks, resuming and video from the command line, as
// a pipeline meets them: files named by the pattern, exit codes a farm can act
// on (0 done, 2 bad input, 1 worth retrying), nothing written on bad input.
#include "support/command_runner.h"

#include <gtest/gtest.h>

#include "io/image_reader.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using limner::testing::CommandResult;
using limner::testing::run_limner;
using limner::testing::run_shell;

const char* kSpinning = R"({
  "render": {"width": 40, "height": 30, "spp": 1},
  "camera": {"position": [0, 1, 5], "look_at": [0, 0, 0]},
  "objects": [{"mesh": "builtin:cube", "subdivision": 1, "transform": {"rotate": [0, 0, 0]}}],
  "animation": {"frames": [1, 6], "fps": 12, "tracks": [
    {"path": "objects.0.transform.rotate", "keys": [[1, [0, 0, 0]], [7, [0, 90, 0]]]}]}
})";

class Sequence : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("limner-seq-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    scene_ = folder_ / "spin.json";
    std::ofstream(scene_) << kSpinning;
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string scene() const { return scene_.string(); }
  std::string at(const std::string& name) const { return (folder_ / name).string(); }
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_))
      if (entry.path() != scene_) names.insert(entry.path().filename().string());
    return names;
  }
  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path folder_, scene_;
};

bool is_image(const fs::path& path, int width, int height) {
  try {
    const limner::DecodedImage image = limner::read_image_file(path, {});
    return image.width == width && image.height == height;
  } catch (const limner::Error&) {
    return false;
  }
}

TEST_F(Sequence, WritesEveryFrameByThePattern) {
  const CommandResult hashes = run_limner("render " + scene() + " --frames 1-3 -q -o " + at("spin.####.png"));
  ASSERT_EQ(hashes.exit_code, 0) << hashes.output;
  const CommandResult printf_style = run_limner("render " + scene() + " --frames 5,7 -q -o " + at("p_%03d.png"));
  ASSERT_EQ(printf_style.exit_code, 0) << printf_style.output;
  EXPECT_EQ(files(), (std::set<std::string>{"spin.0001.png", "spin.0002.png", "spin.0003.png", "p_005.png", "p_007.png"}));
  for (const std::string& name : files()) EXPECT_TRUE(is_image(folder_ / name, 40, 30)) << name;
  // The track turns the cube: consecutive frames differ.
  EXPECT_NE(read(folder_ / "spin.0001.png"), read(folder_ / "spin.0002.png"));
}

TEST_F(Sequence, SameFrameSameBytesAloneOrInASequence) {
  ASSERT_EQ(run_limner("render " + scene() + " --frames 1-3 -q -o " + at("all.#.png")).exit_code, 0);
  ASSERT_EQ(run_limner("render " + scene() + " --frames 2 -q -o " + at("alone.png")).exit_code, 0);
  EXPECT_EQ(read(folder_ / "all.2.png"), read(folder_ / "alone.png"));
}

TEST_F(Sequence, SkipExistingRendersOnlyMissingFrames) {
  ASSERT_EQ(run_limner("render " + scene() + " --frames 1-4 -q -o " + at("r.####.png")).exit_code, 0);
  std::map<std::string, fs::file_time_type> written;
  for (const std::string& name : files()) written[name] = fs::last_write_time(folder_ / name);
  ASSERT_EQ(written.size(), 4u);
  fs::remove(folder_ / "r.0003.png");
  ::usleep(20000);  // so a rewritten file would get a later time
  const CommandResult resumed =
      run_limner("render " + scene() + " --frames 1-4 --skip-existing --stats --progress none -o " + at("r.####.png"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("1 frame rendered, 3 skipped"), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find("r.0003.png"), std::string::npos) << resumed.output;
  EXPECT_EQ(resumed.output.find("r.0001.png"), std::string::npos) << resumed.output;
  EXPECT_TRUE(is_image(folder_ / "r.0003.png", 40, 30));
  for (const std::string name : {"r.0001.png", "r.0002.png", "r.0004.png"})
    EXPECT_EQ(fs::last_write_time(folder_ / name), written[name]) << name << " was rendered again";
}

TEST_F(Sequence, ChunksFromIndexOrTheFarmsEnvironment) {
  const std::string base = "render " + scene() + " --frames 1001-1012 --chunk 4 -q -o " + at("c.####.png");
  ASSERT_EQ(run_limner(base + " --index 0").exit_code, 0);
  EXPECT_EQ(files(), (std::set<std::string>{"c.1001.png", "c.1002.png", "c.1003.png", "c.1004.png"}));
  ASSERT_EQ(run_limner(base, "SLURM_ARRAY_TASK_ID=2").exit_code, 0);
  ASSERT_EQ(run_limner(base, "JOB_COMPLETION_INDEX=1").exit_code, 0);
  std::set<std::string> expected;
  for (int frame = 1001; frame <= 1012; ++frame) expected.insert("c." + std::to_string(frame) + ".png");
  EXPECT_EQ(files(), expected);
  // --index wins over the environment; an index past the last chunk is bad input.
  const CommandResult past = run_limner(base + " --index 3", "SLURM_ARRAY_TASK_ID=0");
  EXPECT_EQ(past.exit_code, 2) << past.output;
  EXPECT_NE(past.output.find("out of range"), std::string::npos) << past.output;
  const CommandResult no_index = run_limner(base);
  EXPECT_EQ(no_index.exit_code, 2) << no_index.output;
  EXPECT_NE(no_index.output.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << no_index.output;
}

TEST_F(Sequence, BadSequencesExitTwoAndWriteNothing) {
  const std::pair<std::string, std::string> cases[] = {
      {"--frames 5-1 -o " + at("a.####.png"), "backwards"},
      {"--frames 1-3x0 -o " + at("a.####.png"), "step"},
      {"--frames 1-3 -o " + at("still.png"), "frame number"},
      {"--frames 1-3 -o " + at("a.%s.png"), "%"},
      {"--frames 1-3 --index 1 -o " + at("a.####.png"), "--chunk"},
      {"--frames 1-3 --chunk 0 --index 0 -o " + at("a.####.png"), "--chunk"},
      {"--frames 1-3 -o " + at("a.####.bmpx"), "bmpx"},
      {"--frames 1-3 --skip-existing -o " + at("film.mp4"), "video"},
      {"--frames 1-3 -o " + at("missing-folder/a.####.png"), "missing-folder"},
  };
  for (const auto& [arguments, fragment] : cases) {
    const CommandResult result = run_limner("render " + scene() + " " + arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.output;
    EXPECT_NE(result.output.find(fragment), std::string::npos) << arguments << "\n" << result.output;
    EXPECT_NE(result.output.find("error:"), std::string::npos) << result.output;
  }
  EXPECT_TRUE(files().empty());
}

TEST_F(Sequence, AFailedWriteIsWorthRetrying) {
  // Frame 2's file name is taken by a folder: the write fails mid-sequence (exit 1), frame 1 stays whole.
  fs::create_directories(folder_ / "w.2.png");
  const CommandResult result = run_limner("render " + scene() + " --frames 1-3 -q -o " + at("w.#.png"));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_TRUE(is_image(folder_ / "w.1.png", 40, 30));
  for (const std::string& name : files()) EXPECT_EQ(name.find("limner-tmp"), std::string::npos) << name;
}

TEST_F(Sequence, StatsShowTheMeshPreparedOnce) {
  const CommandResult result = run_limner("render " + scene() + " --frames 1-4 --stats --progress none -o " + at("s.#.png"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("4 frames rendered, 0 skipped"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("mesh builtin:cube (cube), subdivision level 1: in 4 of 4 frames"), std::string::npos)
      << result.output;
  // One cache for the sequence: the cube is subdivided and its BVH built for frame 1, found for frames 2–4.
  for (const char* kind : {"subdivision", "bvh"}) {
    const size_t line = result.output.find(std::string("prepared ") + kind + ": 1 entry (");
    ASSERT_NE(line, std::string::npos) << kind << "\n" << result.output;
    const std::string text = result.output.substr(line, result.output.find('\n', line) - line);
    EXPECT_NE(text.find("), 3 hits, 1 miss, 1 build ("), std::string::npos) << text;
  }
  EXPECT_NE(result.output.find("preparation cache: "), std::string::npos) << result.output;
  for (const char* part : {"load ", "prepare ", "render ", "write "})
    EXPECT_NE(result.output.find(part), std::string::npos) << part << "\n" << result.output;
}

TEST_F(Sequence, VideoNeedsFfmpegBeforeRendering) {
  const CommandResult result = run_limner("render " + scene() + " -o " + at("film.mp4"), "PATH=");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("ffmpeg"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("wrote"), std::string::npos) << result.output;
  EXPECT_TRUE(files().empty());
}

TEST_F(Sequence, VideoIsH264AtTheScenesFrameRate) {
  if (run_shell("command -v ffmpeg").exit_code != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const CommandResult result = run_limner("render " + scene() + " --progress none -o " + at("film.mp4"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(files(), (std::set<std::string>{"film.mp4"}));  // the frame folder is gone
  if (run_shell("command -v ffprobe").exit_code != 0) GTEST_SKIP() << "ffprobe is not installed";
  const CommandResult probe = run_shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                        "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames -of "
                                        "default=noprint_wrappers=1 " + at("film.mp4"));
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  EXPECT_NE(probe.output.find("codec_name=h264"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("pix_fmt=yuv420p"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("width=40"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("height=30"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("r_frame_rate=12/1"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("nb_read_frames=6"), std::string::npos) << probe.output;  // animation.frames [1, 6]
}

TEST_F(Sequence, HelpShowsSequenceAndFarmExamples) {
  const CommandResult render = run_limner("render --help");
  EXPECT_EQ(render.exit_code, 0) << render.output;
  for (const char* option : {"--frames", "--skip-existing", "--chunk", "--index", "--stats", ".mp4"})
    EXPECT_NE(render.output.find(option), std::string::npos) << option;
  const CommandResult submit = run_limner("submit slurm --help");
  EXPECT_EQ(submit.exit_code, 0) << submit.output;
  for (const char* option : {"--partition", "--dry-run", "--chunk", "Example"})
    EXPECT_NE(submit.output.find(option), std::string::npos) << option;
}

TEST_F(Sequence, SubmitDryRunPrintsTheArrayJob) {
  const CommandResult result = run_limner("submit slurm " + scene() + " --frames 1001-1010 --chunk 4 --spp 2 --set render.paper=#fffaf0 "
                                          "--partition render --dry-run -o " + at("f.####.exr"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("#SBATCH --array=0-2\n"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("#SBATCH --partition=render\n"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find(" render " + scene() + " --frames 1001-1010 --chunk 4 -o"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("--skip-existing"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("--set 'render.paper=#fffaf0' --spp 2"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("--index \"$SLURM_ARRAY_TASK_ID\""), std::string::npos) << result.output;
  EXPECT_TRUE(files().empty());  // a dry run writes nothing
}

TEST_F(Sequence, SubmitChecksBeforeSubmitting) {
  const CommandResult no_sbatch =
      run_limner("submit slurm " + scene() + " --frames 1-12 --chunk 4 -o " + at("f.####.png"), "PATH=");
  EXPECT_EQ(no_sbatch.exit_code, 2) << no_sbatch.output;
  EXPECT_NE(no_sbatch.output.find("sbatch"), std::string::npos) << no_sbatch.output;
  std::ofstream(folder_ / "bad.json") << R"({"objects": [{"mesh": "builtin:cube", "trasnform": {}}]})";
  const CommandResult bad_scene =
      run_limner("submit slurm " + at("bad.json") + " --frames 1-12 --chunk 4 --dry-run -o " + at("f.####.png"));
  EXPECT_EQ(bad_scene.exit_code, 2) << bad_scene.output;
  EXPECT_NE(bad_scene.output.find("did you mean 'transform'"), std::string::npos) << bad_scene.output;
  const CommandResult no_pattern =
      run_limner("submit slurm " + scene() + " --frames 1-12 --chunk 4 --dry-run -o " + at("f.png"));
  EXPECT_EQ(no_pattern.exit_code, 2) << no_pattern.output;
  const CommandResult no_chunk = run_limner("submit slurm " + scene() + " --frames 1-12 --dry-run -o " + at("f.#.png"));
  EXPECT_EQ(no_chunk.exit_code, 2) << no_chunk.output;
  fs::remove(folder_ / "bad.json");
  EXPECT_TRUE(files().empty());
}

}  // namespace
