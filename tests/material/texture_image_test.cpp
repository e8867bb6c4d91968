// Mip-mapped texture lookups against values known by construction: texel
// centres give texels back, a minified checkerboard averages to its mean
// (no aliasing), wrap modes as glTF defines them, sRGB bytes decoded to the
// IEC 61966-2-1 linear values.
#include "material/texture_image.h"

#include "core/color.h"
#include "material/material_test_files.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

// A 4×4 checkerboard of linear 0 and 1 texels, (0, 0) white.
std::shared_ptr<const TextureImage> checker4() {
  std::vector<Vec4f> rgba(16);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) rgba[y * 4 + x] = (x + y) % 2 == 0 ? Vec4f(1, 1, 1, 1) : Vec4f(0, 0, 0, 1);
  return std::make_shared<const TextureImage>("checker", 4, 4, std::move(rgba));
}

TEST(TextureImage, TexelCentresGiveTheTexelsAtTheFinestLevel) {
  const auto image = checker4();
  EXPECT_EQ(image->level_count(), 3);  // 4×4, 2×2, 1×1
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const Vec2f uv((x + 0.5f) / 4.0f, (y + 0.5f) / 4.0f);
      const float expected = (x + y) % 2 == 0 ? 1.0f : 0.0f;
      EXPECT_NEAR(image->sample(uv, 0.0f, TextureWrap::Repeat, TextureWrap::Repeat).x(), expected, 1e-6f) << x << "," << y;
    }
}

TEST(TextureImage, AMinifiedCheckerboardAveragesToGreyInsteadOfAliasing) {
  const auto image = checker4();
  // A footprint of the whole texture: the 1×1 level, the mean ½ everywhere.
  for (float u : {0.1f, 0.37f, 0.8f})
    EXPECT_NEAR(image->sample(Vec2f(u, 0.6f), 1.0f, TextureWrap::Repeat, TextureWrap::Repeat).x(), 0.5f, 1e-6f);
  // Two texels wide: level 1, whose 2×2 texels each average a 2×2 block of the checker: ½ too.
  EXPECT_NEAR(image->sample(Vec2f(0.3f, 0.3f), 0.5f, TextureWrap::Repeat, TextureWrap::Repeat).x(), 0.5f, 1e-6f);
}

TEST(TextureImage, WrapModesFollowGltf) {
  std::vector<Vec4f> ramp = {Vec4f(0, 0, 0, 1), Vec4f(1, 0, 0, 1), Vec4f(2, 0, 0, 1), Vec4f(3, 0, 0, 1)};
  const TextureImage image("ramp", 4, 1, ramp);
  EXPECT_EQ(image.texel(0, 5, 0, TextureWrap::Repeat, TextureWrap::Repeat).x(), 1.0f);
  EXPECT_EQ(image.texel(0, -1, 0, TextureWrap::Repeat, TextureWrap::Repeat).x(), 3.0f);
  EXPECT_EQ(image.texel(0, 6, 0, TextureWrap::Clamp, TextureWrap::Clamp).x(), 3.0f);
  EXPECT_EQ(image.texel(0, -3, 0, TextureWrap::Clamp, TextureWrap::Clamp).x(), 0.0f);
  EXPECT_EQ(image.texel(0, 4, 0, TextureWrap::Mirror, TextureWrap::Mirror).x(), 3.0f);
  EXPECT_EQ(image.texel(0, 5, 0, TextureWrap::Mirror, TextureWrap::Mirror).x(), 2.0f);
  EXPECT_EQ(image.texel(0, -1, 0, TextureWrap::Mirror, TextureWrap::Mirror).x(), 0.0f);
}

TEST(TextureImage, DecodesSrgbBytesToLinearAndKeepsStraightAlpha) {
  const auto dir = testing::material_test_dir("decode");
  // One pixel: sRGB 188 (linear 0.5029), 0, 255; alpha 128 (linear, not premultiplied).
  testing::write_png(dir / "pixel.png", 1, 1, 4, {188, 0, 255, 128});
  const auto image = read_texture_image(dir / "pixel.png", SourceLocation{"test"});
  const Vec4f texel = image->texel(0, 0, 0, TextureWrap::Clamp, TextureWrap::Clamp);
  EXPECT_NEAR(texel.x(), srgb_to_linear(188.0f / 255.0f), 1e-5f);
  EXPECT_NEAR(texel.x(), 0.5029f, 1e-3f);
  EXPECT_NEAR(texel.y(), 0.0f, 1e-6f);
  EXPECT_NEAR(texel.z(), 1.0f, 1e-6f);
  EXPECT_NEAR(texel.w(), 128.0f / 255.0f, 1e-5f);
  EXPECT_TRUE(image->has_alpha());
  std::filesystem::remove_all(dir);
}

TEST(TextureImage, UndecodableBytesAreAnErrorNamingTheTexture) {
  const std::vector<unsigned char> junk = {1, 2, 3, 4, 5, 6, 7, 8};
  try {
    decode_texture_image(junk, "scene.gltf#image 0", SourceLocation{"scene.gltf"});
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(error.message().find("scene.gltf#image 0"), std::string::npos) << error.message();
  }
}

}  // namespace
}  // namespace limner
