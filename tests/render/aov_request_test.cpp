// Asking for some of a look's AOVs (RenderOptions::aovs, look/aov_slots.h):
// the film has exactly the channels asked, and what one channel holds does
// not depend on which others were asked with it, nor does the image.
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

using testing::scene_from_json;

ImageBuffer render(const std::string& style, const std::vector<std::string>& aovs) {
  const SceneDesc scene = scene_from_json(R"({
    "render": {"effects": false, "width": 40, "height": 30, "spp": 2},
    "camera": {"position": [0, 0.6, 4], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [-1, -1, -1], "intensity": 1}],
    "objects": [{"mesh": "builtin:sphere", "style": "s", "subdivision": 1}],
    "styles": {"s": )" + style + R"(}
  })");
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.aovs = aovs;
  options.threads = 1;
  return render_image(render_scene, options);
}

// Channel `name` of `image`, every pixel.
std::vector<float> channel_values(const ImageBuffer& image, const std::string& name) {
  const int c = image.channel_index(name);
  EXPECT_GE(c, 0) << name;
  std::vector<float> values;
  if (c < 0) return values;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) values.push_back(image.pixel(x, y)[c]);
  return values;
}

void expect_one_asked_aov_is_exactly_its_channel(const std::string& style, const std::string& one,
                                                  const std::vector<std::string>& others) {
  std::vector<std::string> all = others;
  all.push_back(one);
  const ImageBuffer alone = render(style, {one});
  const ImageBuffer with_others = render(style, all);
  EXPECT_EQ(alone.channel_names(), (std::vector<std::string>{"R", "G", "B", "A", one}));
  const std::vector<float> values = channel_values(alone, one);
  EXPECT_EQ(values, channel_values(with_others, one));
  // Not all zero: the look wrote it.
  EXPECT_TRUE(std::any_of(values.begin(), values.end(), [](float v) { return v != 0.0f; })) << one;
  for (const char* c : {"R", "G", "B", "A"}) EXPECT_EQ(channel_values(alone, c), channel_values(with_others, c)) << c;
}

TEST(AovRequest, OneWatercolorAovAskedIsExactlyThatChannel) {
  const std::string style = R"({"look": "watercolor", "layers": [
      {"kind": "diffuse", "paint": "french_ultramarine"}, {"kind": "unlit", "paint": "burnt_umber"}]})";
  expect_one_asked_aov_is_exactly_its_channel(style, "layer1.thickness", {"k1", "dir2", "layer0.texture", "layer0.thickness"});
}

TEST(AovRequest, OnePainterlyAovAskedIsExactlyThatChannel) {
  const std::string style = R"({"look": "painterly", "strokes": {"layers": 2}})";
  expect_one_asked_aov_is_exactly_its_channel(style, "layer2.alpha", {"painterly_uv", "underpainting.color", "layer1.color"});
}

}  // namespace
}  // namespace limner
