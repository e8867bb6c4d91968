// `limner paints` as a user meets it: the twelve built-in paints with their
// coefficients, a scene's own paints, the swatch chart, and bad input.
#include "support/command_runner.h"

#include <gtest/gtest.h>

#include "support/image_files.h"
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using limner::testing::CommandResult;
using limner::testing::run_limner;
using limner::testing::run_shell;

fs::path scratch_folder() {
  const fs::path folder = fs::temp_directory_path() / ("limner-paints-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder;
}

TEST(PaintsCommand, ListsCurtisTwelvePaintsWithTheirCoefficients) {
  const CommandResult result = run_limner("paints");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* name : {"quinacridone_rose", "indian_red", "cadmium_yellow", "hookers_green", "cerulean_blue",
                           "burnt_umber", "cadmium_red", "brilliant_orange", "hansa_yellow", "phthalo_green",
                           "french_ultramarine", "interference_lilac"})
    EXPECT_NE(result.output.find(name), std::string::npos) << name;
  // Curtis' Fig. 5 values for quinacridone rose: K = (0.22, 1.47, 0.57), S = (0.05, 0.003, 0.03).
  EXPECT_NE(result.output.find(" 0.220  1.470  0.570   0.050  0.003  0.030"), std::string::npos) << result.output;
}

TEST(PaintsCommand, WritesTheSwatchChartAndListsScenePaints) {
  const fs::path folder = scratch_folder();
  const fs::path scene = folder / "scene.json";
  std::ofstream(scene) << R"({"paints": {"ochre": {"over_white": "#d8a040", "over_black": "#302010"}},
                             "objects": [{"mesh": "builtin:cube"}]})";
  const fs::path chart = folder / "chart.png";
  const CommandResult result = run_limner("paints " + scene.string() + " -o " + chart.string() + " --swatch 8");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("ochre"), std::string::npos);
  const limner::testing::FileImage image = limner::testing::read_png_file(chart);
  ASSERT_TRUE(image.ok) << image.error;
  // 13 paints, swatch 8, gap 1, pitch 9: width max(10·9 + 3, 1 + 13·9) = 118, height 2 + 2·13·9 = 236.
  EXPECT_EQ(image.width, 118);
  EXPECT_EQ(image.height, 236);
  fs::remove_all(folder);
}

TEST(PaintsCommand, BadInputExitsTwoAndWritesNothing) {
  const fs::path folder = scratch_folder();
  CommandResult result = run_limner("paints -o " + (folder / "chart.bmp").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_FALSE(fs::exists(folder / "chart.bmp"));
  const fs::path scene = folder / "bad.json";
  std::ofstream(scene) << R"({"paints": {"mud": {"K": [1, 1, 1]}}, "objects": [{"mesh": "builtin:cube"}]})";
  result = run_limner("paints " + scene.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("K but not S"), std::string::npos) << result.output;
  result = run_limner("paints --help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.output.find("Examples"), std::string::npos);
  fs::remove_all(folder);
}

}  // namespace
