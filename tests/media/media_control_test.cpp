// Art direction per vertex and by a texture (issue 13): a control channel of
// 0 turns its effect off exactly where it is 0 and leaves the rest as the
// keys set it. Two squares side by side, seen head on, the left one's vertex
// colours (or the texture over the left half) 0 in red, the right one's 1:
// against renders without a control, with the effect at its strength and
// with it off, the left half must be the "off" image and the right half the
// "on" image, pixel for pixel.
#include "render/renderer.h"
#include "support/gltf_builder.h"
#include "support/image_files.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace limner {
namespace {

namespace fs = std::filesystem;
using testing::scene_from_json;

fs::path test_dir() {
  const fs::path dir = fs::temp_directory_path() / ("limner_media_control_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// Squares [−1, 0] and [0, 1] × [−1, 1] in z = 0 facing +Z, each with its own
// vertices: the left ones coloured (r_left, 1, 1, 1), the right ones (1, 1, 1, 1);
// UVs across both, u = ¼ + (x + 1)/4: the middle half of a texture, so that
// the squares' outer edges lie away from where a repeating texture's
// bilinear filter blends its last column with its first.
fs::path write_squares(const fs::path& file, float r_left) {
  testing::GltfBuilder gltf;
  std::vector<float> positions, normals, uvs, colors;
  for (int square = 0; square < 2; ++square) {
    const float x0 = square == 0 ? -1.0f : 0.0f, x1 = x0 + 1.0f;
    for (const auto& [x, y] : {std::pair{x0, -1.0f}, std::pair{x1, -1.0f}, std::pair{x1, 1.0f}, std::pair{x0, 1.0f}}) {
      positions.insert(positions.end(), {x, y, 0.0f});
      normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
      uvs.insert(uvs.end(), {0.25f + (x + 1.0f) / 4.0f, (1.0f - y) / 2.0f});
      colors.insert(colors.end(), {square == 0 ? r_left : 1.0f, 1.0f, 1.0f, 1.0f});
    }
  }
  const nlohmann::json attributes = {{"POSITION", gltf.add_vec3(positions)},
                                     {"NORMAL", gltf.add_vec3(normals)},
                                     {"TEXCOORD_0", gltf.add_floats(uvs, "VEC2")},
                                     {"COLOR_0", gltf.add_floats(colors, "VEC4")}};
  const int indices = gltf.add_indices(std::vector<uint16_t>{0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7}, testing::kGltfUnsignedShort);
  gltf.add_mesh("squares", {{"attributes", attributes}, {"indices", indices}});
  gltf.set_scene({gltf.add_node({{"name", "Squares"}, {"mesh", 0}})});
  return gltf.write_gltf(file);
}

ImageBuffer render(const fs::path& mesh, const std::string& effects) {
  const std::string text = R"({
    "render": {"width": 64, "height": 48, "spp": 1, "filter": "box", "paper": {"relief": {"strength": 0}}},
    "camera": {"type": "orthographic", "height": 2, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "lights": [{"type": "ambient", "intensity": 0.3}],
    "objects": [{"mesh": ")" + mesh.string() + R"(", "style": "s", "subdivision": 0}],
    "styles": {"s": {"look": "watercolor", "layers": [{"kind": "diffuse", "paint": "french_ultramarine"}],
                     "effects": )" + effects + R"(}}
  })";
  const SceneDesc desc = scene_from_json(text);
  const RenderScene scene(desc);  // keeps a reference to desc
  // Flat paper: where no effect acts the passes leave the traced colour exactly, as a render without them has it.
  return render_image(scene, RenderOptions{});
}

// Every pixel of the left half (x < 32) equals `left`'s, of the right half `right`'s.
// `blend`: columns either side of x = 32 left out, where a filtered texture blends its two halves;
// `tolerance` 0: exactly.
void expect_halves(const ImageBuffer& image, const ImageBuffer& left, const ImageBuffer& right, const char* what,
                   int blend = 0, float tolerance = 0.0f) {
  int differs_left = 0, differs_right = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      if (x >= 32 - blend && x < 32 + blend) continue;
      const ImageBuffer& expected = x < 32 ? left : right;
      for (int c = 0; c < image.channel_count(); ++c)
        ASSERT_NEAR(image.at(x, y, c), expected.at(x, y, c), tolerance) << what << ": pixel " << x << "," << y << " channel " << c;
      bool differs = false;
      for (int c = 0; c < image.channel_count(); ++c) differs = differs || left.at(x, y, c) != right.at(x, y, c);
      (x < 32 ? differs_left : differs_right) += differs;
    }
  // The effect shows on both halves, so the comparison above could fail.
  EXPECT_GT(differs_left, 500) << what;
  EXPECT_GT(differs_right, 500) << what;
}

const char* kOn = R"({"granulation": 3, "edge_darkening": 0, "turbulence": 0})";
const char* kOff = R"({"granulation": 0, "edge_darkening": 0, "turbulence": 0})";

TEST(MediaControl, AVertexColourOfZeroTurnsItsEffectOffThereAndLeavesTheRest) {
  const fs::path dir = test_dir();
  const fs::path mesh = write_squares(dir / "squares.gltf", 0.0f);
  const ImageBuffer on = render(mesh, kOn), off = render(mesh, kOff);
  const ImageBuffer controlled = render(mesh, R"({"granulation": 3, "edge_darkening": 0, "turbulence": 0,
      "control": {"from": "vertex_colors", "r": "granulation"}})");
  expect_halves(controlled, off, on, "granulation by vertex colour");
  // Turbulence, applied while shading, the same way (through the green channel, 1 on both: nothing changes).
  const ImageBuffer turbulent = render(mesh, R"({"granulation": 0, "edge_darkening": 0, "turbulence": 0.8})");
  const ImageBuffer turbulence_controlled = render(mesh, R"({"granulation": 0, "edge_darkening": 0, "turbulence": 0.8,
      "control": {"from": "vertex_colors", "r": "turbulence"}})");
  expect_halves(turbulence_controlled, off, turbulent, "turbulence by vertex colour");
  fs::remove_all(dir);
}

// The texture is filtered (bilinear, repeating): with u over the whole texture
// the squares' outer columns blended its two halves across the wrap, so the
// squares take the middle half of it (write_squares).
TEST(MediaControl, ATextureNamedInTheStyleDrivesAnEffectTheSameWay) {
  const fs::path dir = test_dir();
  const fs::path mesh = write_squares(dir / "squares.gltf", 1.0f);  // vertex colours 1: not used here
  // 64×8 texels: red 0 over u < ½ (the left square, u from ¼), 255 over the right one (to ¾).
  std::vector<unsigned char> pixels(64 * 8 * 3, 255);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 32; ++x) pixels[(y * 64 + x) * 3] = 0;
  testing::write_png_file(dir / "control.png", 64, 8, 3, pixels);
  const ImageBuffer on = render(mesh, kOn), off = render(mesh, kOff);
  const ImageBuffer controlled = render(mesh, R"({"granulation": 3, "edge_darkening": 0, "turbulence": 0,
      "control": {"from": ")" + (dir / "control.png").string() + R"(", "r": "granulation"}})");
  // Bilinear: texels 31 and 32 meet at u = ½; a stored 255 comes back through sRGB as 1 within float rounding.
  expect_halves(controlled, off, on, "granulation by texture", 1, 1e-5f);
  fs::remove_all(dir);
}

TEST(MediaControl, BadControlsAreErrorsAtTheirLocation) {
  const fs::path dir = test_dir();
  const fs::path mesh = write_squares(dir / "squares.gltf", 0.0f);
  for (const char* control : {R"({"from": "vertex_colors", "r": "bleding"})", R"({"r": "bleeding"})",
                              R"({"from": "vertex_colors", "r": "bleeding", "g": "bleeding"})",
                              R"({"from": "no-such-file.png", "r": "bleeding"})",
                              R"({"from": "vertex_colors", "x": "bleeding"})"}) {
    try {
      render(mesh, std::string(R"({"control": )") + control + "}");
      ADD_FAILURE() << control << " was accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.kind(), ErrorKind::BadInput) << control << ": " << error.what();
      EXPECT_NE(std::string(error.what()).find("control"), std::string::npos) << error.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace limner
