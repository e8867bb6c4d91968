// Every bad input of the painterly look is a BadInput error at its place in
// the scene file, naming what is wrong; the command line exits with 2.
#include "support/test_paths.h"
#include "render/render_scene.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include "support/image_files.h"
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;
using testing::scene_from_json;

std::string scene_with_style(const std::string& style, const std::string& mesh = "builtin:sphere") {
  return R"({
  "objects": [{"name": "vase", "mesh": ")" + mesh + R"(", "style": "paint"}],
  "styles": {"paint": )" + style + R"(}
})";
}

// The BadInput error building the scene gives, or fails the test.
Error render_scene_error(const std::string& text) {
  try {
    const SceneDesc scene = scene_from_json(text);
    const RenderScene render_scene(scene);
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput) << error.formatted();
    return error;
  }
  ADD_FAILURE() << "expected an error for\n" << text;
  return Error(ErrorKind::BadInput, {}, "");
}

void expect_message(const Error& error, const std::string& part) {
  EXPECT_NE(error.formatted().find(part), std::string::npos) << "'" << part << "' not in: " << error.formatted();
}

fs::path temporary_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("limner-painterly-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(PainterlyErrors, UnknownKeysSuggestTheClosest) {
  const Error top = render_scene_error(scene_with_style(R"({"look": "painterly", "base_colour": "#ff0000"})"));
  expect_message(top, "unknown key 'base_colour'");
  expect_message(top, "did you mean 'base_color'");
  EXPECT_EQ(top.where().line, 3);
  const Error nested = render_scene_error(scene_with_style(R"({"look": "painterly", "strokes": {"layer": 3}})"));
  expect_message(nested, "unknown key 'layer'");
  expect_message(nested, "did you mean 'layers'");
  expect_message(nested, "styles.paint.strokes.layer");
  const Error jitter = render_scene_error(
      scene_with_style(R"({"look": "painterly", "strokes": {"jitter": {"rotate": 10}}})"));
  expect_message(jitter, "unknown key 'rotate'");
  const Error uv = render_scene_error(scene_with_style(R"({"look": "painterly", "uv": {"projeciton": "planar"}})"));
  expect_message(uv, "did you mean 'projection'");
}

TEST(PainterlyErrors, BadProjectionAndAxis) {
  const Error projection =
      render_scene_error(scene_with_style(R"({"look": "painterly", "uv": {"projection": "cubic"}})"));
  expect_message(projection, "projection must be one of 'auto', 'mesh', 'planar', 'cylindrical', 'spherical', 'box'");
  expect_message(projection, "styles.paint.uv.projection");
  const Error typo = render_scene_error(scene_with_style(R"({"look": "painterly", "uv": {"projection": "sphercal"}})"));
  expect_message(typo, "did you mean 'spherical'");
  const Error axis = render_scene_error(scene_with_style(R"({"look": "painterly", "uv": {"axis": "w"}})"));
  expect_message(axis, "axis must be one of 'x', 'y', 'z'");
  const Error zero = render_scene_error(scene_with_style(R"({"look": "painterly", "uv": {"axis": [0, 0, 0]}})"));
  expect_message(zero, "axis must not be the zero vector");
}

TEST(PainterlyErrors, OutOfRangeValues) {
  const Error threshold =
      render_scene_error(scene_with_style(R"({"look": "painterly", "underpainting": {"threshold": 120}})"));
  expect_message(threshold, "threshold must be between 0 and 90, got 120");
  expect_message(threshold, "styles.paint.underpainting.threshold");
  EXPECT_EQ(threshold.where().line, 3);
  const Error outline = render_scene_error(scene_with_style(R"({"look": "painterly", "outline": {"threshold": -0.2}})"));
  expect_message(outline, "threshold must be between 0 and 1");
  const Error layers = render_scene_error(scene_with_style(R"({"look": "painterly", "strokes": {"layers": 40}})"));
  expect_message(layers, "layers must be between 0 and 32");
  const Error sides = render_scene_error(scene_with_style(R"({"look": "painterly", "sides": "both"})"));
  expect_message(sides, "sides must be one of 'double', 'single'");
  const Error depth = render_scene_error(
      scene_with_style(R"({"look": "painterly", "depth_cue": {"near": 10, "far": 5}})"));
  expect_message(depth, "far must be greater than near");
  const Error paint = render_scene_error(scene_with_style(R"({"look": "painterly", "diffuse_paint": "hansa_yellow"})"));
  expect_message(paint, "diffuse_paint is used only with \"compositing\": \"km\"");
  const Error unknown_paint = render_scene_error(
      scene_with_style(R"({"look": "painterly", "compositing": "km", "shadow_paint": "no_such_paint"})"));
  expect_message(unknown_paint, "no_such_paint");
}

TEST(PainterlyErrors, ExplicitMeshProjectionOnAMeshWithoutUVsNamesTheObject) {
  const fs::path folder = temporary_folder("nouv");
  // A tetrahedron with positions and faces only: no texture coordinates.
  std::ofstream(folder / "tetra.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const std::string mesh = (folder / "tetra.obj").string();
  const Error error = render_scene_error(scene_with_style(R"({"look": "painterly", "uv": {"projection": "mesh"}})", mesh));
  expect_message(error, "object 'vase' has no texture coordinates");
  expect_message(error, "uv.projection \"mesh\"");
  EXPECT_EQ(error.where().line, 3);  // the style
  // A projection does not need them, and without one (auto) the box projection is used.
  const SceneDesc scene = scene_from_json(scene_with_style(R"({"look": "painterly", "uv": {"projection": "planar"}})", mesh));
  EXPECT_NO_THROW(RenderScene{scene});
  const SceneDesc automatic = scene_from_json(scene_with_style(R"({"look": "painterly"})", mesh));
  EXPECT_NO_THROW(RenderScene{automatic});
  fs::remove_all(folder);
}

TEST(PainterlyErrors, MissingAndUnreadableBrushesAreNamed) {
  const Error missing = render_scene_error(scene_with_style(
      R"({"look": "painterly", "strokes": {"brushes": ["builtin:round", "brushes/none.png"]}})"));
  expect_message(missing, "brushes/none.png");
  expect_message(missing, "does not exist");
  expect_message(missing, "styles.paint.strokes.brushes[1]");
  const Error builtin = render_scene_error(scene_with_style(R"({"look": "painterly", "strokes": {"brushes": ["builtin:flatt"]}})"));
  expect_message(builtin, "did you mean 'builtin:flat'");
  const Error empty = render_scene_error(scene_with_style(R"({"look": "painterly", "strokes": {"brushes": []}})"));
  expect_message(empty, "brushes must be an array of 1 to 16 brushes");
  const Error number = render_scene_error(scene_with_style(R"({"look": "painterly", "strokes": {"brushes": [3]}})"));
  expect_message(number, "brushes[0] must be a string");

  const fs::path folder = temporary_folder("unreadable");
  std::ofstream(folder / "garbage.png") << "not an image at all";
  auto document = JsonDocument::parse_text(
      scene_with_style(R"({"look": "painterly", "strokes": {"brushes": ["garbage.png"]}})"), "scene.json", folder);
  try {
    const SceneDesc scene = load_scene_document(document);
    const RenderScene render_scene(scene);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    expect_message(error, "garbage.png");
    expect_message(error, "cannot read brush image");
  }
  fs::remove_all(folder);
}

TEST(PainterlyErrors, BrushesAreFoundBesideTheSceneFile) {
  const fs::path folder = temporary_folder("relative");
  fs::create_directories(folder / "brushes");
  const std::string file = (folder / "brushes" / "dab.png").string();
  std::vector<unsigned char> pixels(64, 0);
  pixels[3 * 8 + 3] = pixels[3 * 8 + 4] = pixels[4 * 8 + 3] = pixels[4 * 8 + 4] = 255;
  ASSERT_TRUE(testing::write_png_file(file, 8, 8, 1, pixels));
  auto document = JsonDocument::parse_text(
      scene_with_style(R"({"look": "painterly", "strokes": {"brushes": ["brushes/dab.png"]}})"), "scene.json", folder);
  const SceneDesc scene = load_scene_document(document);
  EXPECT_NO_THROW(RenderScene{scene});
  fs::remove_all(folder);
}

TEST(PainterlyErrors, CommandLineExitsWithTwoNamingTheBrush) {
  const fs::path folder = temporary_folder("cli");
  std::ofstream(folder / "scene.json") << R"({
  "render": {"width": 16, "height": 16, "spp": 1},
  "objects": [{"mesh": "builtin:sphere", "style": "paint"}],
  "styles": {"paint": {"look": "painterly", "strokes": {"brushes": ["my_missing_brush.tif"]}}}
})";
  const std::string command = limner::testing::limner_binary() + " render " + (folder / "scene.json").string() + " -o " +
                              (folder / "out.png").string() + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  size_t count;
  while ((count = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, count);
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << output;
  EXPECT_NE(output.find("my_missing_brush.tif"), std::string::npos) << output;
  EXPECT_NE(output.find("scene.json:4:"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(folder / "out.png"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace limner
