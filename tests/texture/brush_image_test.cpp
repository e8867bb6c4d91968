// Brush images: the built-in brushes' shapes, bilinear sampling, reading
// users' files (written here with libpng), the cache, and bad files.
#include "core/math.h"
#include "texture/brush_image.h"
#include "texture/builtin_brushes.h"

#include "support/image_files.h"
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;

fs::path temporary_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("limner-brush-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void write_png(const fs::path& path, int width, int height, int channels, const std::vector<unsigned char>& pixels) {
  ASSERT_TRUE(testing::write_png_file(path, width, height, channels, pixels));
}

// Extent of the texels above `level` along x and y, in image widths.
Vec2f extent(const BrushImage& brush, float level) {
  int x0 = brush.width(), x1 = -1, y0 = brush.height(), y1 = -1;
  for (int y = 0; y < brush.height(); ++y)
    for (int x = 0; x < brush.width(); ++x)
      if (brush.at(x, y) > level) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  if (x1 < 0) return Vec2f::Zero();
  return Vec2f(float(x1 - x0 + 1) / brush.width(), float(y1 - y0 + 1) / brush.height());
}

TEST(BuiltinBrushes, AtLeastThreeDistinctDeterministicMasks) {
  const std::vector<std::string> names = builtin_brush_names();
  ASSERT_GE(names.size(), 3u);
  for (const std::string& name : names) {
    const BrushImage brush = make_builtin_brush(name, {});
    EXPECT_EQ(brush.name(), "builtin:" + name);
    EXPECT_EQ(brush.width(), 128);
    float low = 1.0f, high = 0.0f;
    for (int y = 0; y < brush.height(); ++y)
      for (int x = 0; x < brush.width(); ++x) {
        low = std::min(low, brush.at(x, y));
        high = std::max(high, brush.at(x, y));
      }
    EXPECT_GE(low, 0.0f) << name;
    EXPECT_LE(high, 1.0f) << name;
    EXPECT_GT(high, 0.7f) << name << " has no opaque paint";
    // A stroke, not a full square: transparent border, partial coverage.
    EXPECT_GT(brush.coverage(), 0.03f) << name;
    EXPECT_LT(brush.coverage(), 0.6f) << name;
    for (int i = 0; i < brush.width(); ++i) {
      EXPECT_LT(brush.at(i, 0), 1e-3f) << name;
      EXPECT_LT(brush.at(0, i), 1e-3f) << name;
      EXPECT_LT(brush.at(i, brush.height() - 1), 1e-3f) << name;
    }
    EXPECT_LE(brush.reach(), std::sqrt(0.5f) + 1e-6f);
    const BrushImage again = make_builtin_brush(name, {});
    for (int y = 0; y < brush.height(); y += 7)
      for (int x = 0; x < brush.width(); x += 7) EXPECT_EQ(brush.at(x, y), again.at(x, y)) << name;
  }
}

TEST(BuiltinBrushes, ShapesAreWhatTheirNamesSay) {
  const BrushImage round = make_builtin_brush("round", {});
  const Vec2f round_extent = extent(round, 0.3f);
  EXPECT_NEAR(round_extent.x() / round_extent.y(), 1.0f, 0.15f);
  EXPECT_GT(round.sample(0.5f, 0.5f), 0.6f);
  // Long strokes along s: much longer than wide.
  for (const char* name : {"flat", "tapered", "dry"}) {
    const Vec2f e = extent(make_builtin_brush(name, {}), 0.3f);
    EXPECT_GT(e.x(), 1.8f * e.y()) << name;
  }
  // The tapered stroke is thin at its ends and widest in its middle.
  const BrushImage tapered = make_builtin_brush("tapered", {});
  auto width_at = [&](int x) {
    int count = 0;
    for (int y = 0; y < tapered.height(); ++y) count += tapered.at(x, y) > 0.3f;
    return count;
  };
  EXPECT_GT(width_at(64), 3 * std::max(1, width_at(12)));
  // The flat bristle stroke has streaks: alpha varies across it inside the band.
  const BrushImage flat = make_builtin_brush("flat", {});
  float low = 1.0f, high = 0.0f;
  for (int y = 52; y < 76; ++y) {
    low = std::min(low, flat.at(40, y));
    high = std::max(high, flat.at(40, y));
  }
  EXPECT_GT(high - low, 0.25f);
}

TEST(BuiltinBrushes, UnknownNameSuggestsTheClosest) {
  try {
    make_builtin_brush("rond", SourceLocation{"scene.json", 3, 7, ""});
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find("builtin:rond"), std::string::npos) << error.message();
    EXPECT_NE(error.message().find("did you mean 'builtin:round'"), std::string::npos) << error.message();
    EXPECT_EQ(error.where().line, 3);
  }
}

TEST(BrushImage, BilinearSamplingAndReach) {
  // 4×4 with one opaque texel at (1, 2).
  std::vector<float> alpha(16, 0.0f);
  alpha[2 * 4 + 1] = 1.0f;
  const BrushImage brush("dot", 4, 4, alpha);
  EXPECT_FLOAT_EQ(brush.sample(1.5f / 4, 2.5f / 4), 1.0f);   // the texel's centre
  EXPECT_FLOAT_EQ(brush.sample(2.0f / 4, 2.5f / 4), 0.5f);   // halfway to its right neighbour
  EXPECT_FLOAT_EQ(brush.sample(2.0f / 4, 3.0f / 4), 0.25f);  // between four texels
  EXPECT_EQ(brush.sample(-0.1f, 0.5f), 0.0f);
  EXPECT_EQ(brush.sample(0.5f, 1.0f), 0.0f);
  EXPECT_FLOAT_EQ(brush.coverage(), 1.0f / 16.0f);
  // Every point with non-zero alpha lies within reach of the centre.
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float s = (x + 0.5f) / 64, t = (y + 0.5f) / 64;
      if (brush.sample(s, t) > 0.0f) {
        EXPECT_LE(std::hypot(s - 0.5f, t - 0.5f), brush.reach());
      }
    }
}

TEST(BrushImage, ReadsGrayscaleRgbAndRgbaFiles) {
  const fs::path folder = temporary_folder("read");
  // 2×1 gray: values stored as they are (128 → 128/255), padded to a centred 2×2 square.
  write_png(folder / "gray.png", 2, 1, 1, {255, 128});
  const BrushImage gray = load_brush_image(folder / "gray.png", {});
  ASSERT_EQ(gray.width(), 2);
  ASSERT_EQ(gray.height(), 2);
  EXPECT_NEAR(gray.at(0, 0), 1.0f, 1e-6f);
  EXPECT_NEAR(gray.at(1, 0), 128.0f / 255.0f, 1e-6f);
  EXPECT_EQ(gray.at(0, 1), 0.0f);
  // RGB: Rec. 709 luminance; RGBA: luminance × alpha.
  write_png(folder / "rgb.png", 1, 1, 3, {255, 0, 0});
  EXPECT_NEAR(load_brush_image(folder / "rgb.png", {}).at(0, 0), 0.2126f, 1e-5f);
  write_png(folder / "rgba.png", 1, 1, 4, {255, 255, 255, 51});
  EXPECT_NEAR(load_brush_image(folder / "rgba.png", {}).at(0, 0), 0.2f, 1e-5f);
  fs::remove_all(folder);
}

TEST(BrushImage, FindBrushResolvesRelativePathsAndCaches) {
  const fs::path folder = temporary_folder("find");
  write_png(folder / "dab.png", 3, 3, 1, {0, 0, 0, 0, 200, 0, 0, 0, 0});
  PreparationCache cache;
  const auto first = find_brush("dab.png", folder, {}, &cache);
  const auto second = find_brush("dab.png", folder, {}, &cache);
  EXPECT_EQ(first.get(), second.get());
  EXPECT_NEAR(first->at(1, 1), 200.0f / 255.0f, 1e-6f);
  const auto builtin = find_brush("builtin:round", {}, {}, &cache);
  EXPECT_EQ(builtin.get(), find_brush("builtin:round", folder, {}, &cache).get());
  EXPECT_EQ(builtin->name(), "builtin:round");
  // Without a cache, or with another, it is read again.
  EXPECT_NE(find_brush("dab.png", folder, {}).get(), first.get());
  PreparationCache other;
  EXPECT_NE(find_brush("dab.png", folder, {}, &other).get(), first.get());
  // A changed file (another size) is read again.
  std::vector<unsigned char> bigger(25, 0);
  bigger[12] = 100;
  write_png(folder / "dab.png", 5, 5, 1, bigger);
  const auto changed = find_brush("dab.png", folder, {}, &cache);
  EXPECT_EQ(changed->width(), 5);
  EXPECT_NEAR(changed->at(2, 2), 100.0f / 255.0f, 1e-6f);
  fs::remove_all(folder);
}

TEST(BrushImage, MissingAndUnreadableFilesAreErrorsNamingThem) {
  const fs::path folder = temporary_folder("bad");
  const SourceLocation where{"scene.json", 12, 5, "styles.paint.strokes.brushes[1]"};
  try {
    find_brush("no_such_brush.png", folder, where);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find("no_such_brush.png"), std::string::npos) << error.message();
    EXPECT_EQ(error.where().line, 12);
  }
  std::ofstream(folder / "broken.png") << "this is not a PNG file";
  try {
    find_brush("broken.png", folder, where);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find("broken.png"), std::string::npos) << error.message();
    EXPECT_NE(error.message().find("cannot read"), std::string::npos) << error.message();
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace limner
