// Keyframe interpolation against values worked out by hand: linear blends,
// step holds, and smooth = cubic Hermite with flat ends (smoothstep for two
// keys: 3s² − 2s³) and central-difference tangents inside.
#include "scene/keyframe_track.h"

#include "core/color.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

KeyframeTrack track(std::vector<std::pair<double, Json>> keys, Interpolation interpolation) {
  std::vector<Keyframe> keyframes;
  for (auto& [frame, value] : keys) keyframes.push_back(Keyframe{frame, value, SourceLocation{"test.json", 1, 1}});
  return KeyframeTrack(std::move(keyframes), interpolation);
}

TEST(KeyframeTrack, LinearAtAndBetweenKeys) {
  const KeyframeTrack t = track({{1, 0.0}, {11, 10.0}, {21, 30.0}}, Interpolation::Linear);
  EXPECT_DOUBLE_EQ(t.evaluate(1).get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t.evaluate(11).get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(t.evaluate(21).get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(t.evaluate(6).get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(t.evaluate(16).get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(t.evaluate(13.5).get<double>(), 15.0);
  // Held before the first key and after the last.
  EXPECT_DOUBLE_EQ(t.evaluate(-5).get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t.evaluate(100).get<double>(), 30.0);
}

TEST(KeyframeTrack, LinearVectorsPerComponent) {
  const KeyframeTrack t = track({{1, Json::array({0, 0, 0})}, {49, Json::array({0, 360, -48})}}, Interpolation::Linear);
  const Json middle = t.evaluate(25);
  ASSERT_TRUE(middle.is_array());
  ASSERT_EQ(middle.size(), 3u);
  EXPECT_DOUBLE_EQ(middle[0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(middle[1].get<double>(), 180.0);
  EXPECT_DOUBLE_EQ(middle[2].get<double>(), -24.0);
  EXPECT_DOUBLE_EQ(t.evaluate(2)[1].get<double>(), 7.5);
}

TEST(KeyframeTrack, IntegerKeysGiveIntegersWhereTheResultIsWhole) {
  const KeyframeTrack t = track({{1, 2}, {3, 6}}, Interpolation::Linear);
  EXPECT_TRUE(t.evaluate(2).is_number_integer());
  EXPECT_EQ(t.evaluate(2).get<int>(), 4);
  EXPECT_TRUE(t.evaluate(1.5).is_number_integer());  // 2 + ¼·4 = 3
  EXPECT_FALSE(t.evaluate(1.25).is_number_integer());
  EXPECT_DOUBLE_EQ(t.evaluate(1.25).get<double>(), 2.5);
}

TEST(KeyframeTrack, StepHoldsUntilTheNextKey) {
  const KeyframeTrack t = track({{1, 1.0}, {5, 2.0}, {9, 3.0}}, Interpolation::Step);
  EXPECT_DOUBLE_EQ(t.evaluate(1).get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(t.evaluate(4.999).get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(t.evaluate(5).get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(t.evaluate(8).get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(t.evaluate(9).get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(t.evaluate(0).get<double>(), 1.0);
}

TEST(KeyframeTrack, StepSwitchesValuesThatCannotBeInterpolated) {
  const KeyframeTrack t = track({{1, "indian_red"}, {10, "hookers_green"}}, Interpolation::Step);
  EXPECT_EQ(t.evaluate(9).get<std::string>(), "indian_red");
  EXPECT_EQ(t.evaluate(10).get<std::string>(), "hookers_green");
  EXPECT_THROW(track({{1, "indian_red"}, {10, "hookers_green"}}, Interpolation::Linear), Error);
  EXPECT_THROW(track({{1, true}, {10, false}}, Interpolation::Smooth), Error);
}

TEST(KeyframeTrack, SmoothWithTwoKeysIsSmoothstep) {
  const KeyframeTrack t = track({{0, 10.0}, {4, 30.0}}, Interpolation::Smooth);
  EXPECT_DOUBLE_EQ(t.evaluate(0).get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(t.evaluate(4).get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(t.evaluate(2).get<double>(), 20.0);
  // s = 1/4: 3/16 − 2/64 = 0.15625.
  EXPECT_NEAR(t.evaluate(1).get<double>(), 10.0 + 20.0 * 0.15625, 1e-12);
  EXPECT_NEAR(t.evaluate(3).get<double>(), 10.0 + 20.0 * (1.0 - 0.15625), 1e-12);
}

TEST(KeyframeTrack, SmoothInsideUsesCentralDifferences) {
  // Keys (0,0), (1,1), (3,5): the middle tangent is (5 − 0)/(3 − 0) = 5/3, the ends are flat.
  const KeyframeTrack t = track({{0, 0.0}, {1, 1.0}, {3, 5.0}}, Interpolation::Smooth);
  EXPECT_DOUBLE_EQ(t.evaluate(1).get<double>(), 1.0);
  // Segment [0, 1] at s = ½: h00 = ½, h10 = ⅛, h01 = ½, h11 = −⅛; span 1:
  // 0·½ + 0 + 1·½ + (−⅛)·1·(5/3) = 0.5 − 5/24.
  EXPECT_NEAR(t.evaluate(0.5).get<double>(), 0.5 - 5.0 / 24.0, 1e-12);
  // Segment [1, 3] at s = ½, span 2: 1·½ + ⅛·2·(5/3) + 5·½ + 0 = 3 + 5/12.
  EXPECT_NEAR(t.evaluate(2).get<double>(), 3.0 + 5.0 / 12.0, 1e-12);
}

TEST(KeyframeTrack, SmoothIsFlatAtAPeak) {
  // (0,0), (1,1), (2,0): the peak's tangent is zero, so nothing exceeds 1.
  const KeyframeTrack t = track({{0, 0.0}, {1, 1.0}, {2, 0.0}}, Interpolation::Smooth);
  for (double f = 0.0; f <= 2.0; f += 0.05) EXPECT_LE(t.evaluate(f).get<double>(), 1.0 + 1e-12) << f;
  EXPECT_DOUBLE_EQ(t.evaluate(0.5).get<double>(), 0.5);
}

TEST(KeyframeTrack, ColoursInterpolateInLinearRgb) {
  const KeyframeTrack t = track({{1, "#000000"}, {3, "#ffffff"}}, Interpolation::Linear);
  const Json middle = t.evaluate(2);
  ASSERT_TRUE(middle.is_array());
  ASSERT_EQ(middle.size(), 3u);
  // Halfway in linear light is 0.5, which is sRGB #bcbcbc, not #808080.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(middle[c].get<double>(), 0.5, 1e-6);
  Rgb red;
  ASSERT_TRUE(parse_hex_color("#ff0000", red));
  const KeyframeTrack mixed = track({{0, "#ff0000"}, {10, Json::array({0.0, 0.0, 1.0})}}, Interpolation::Linear);
  const Json quarter = mixed.evaluate(2.5);
  EXPECT_NEAR(quarter[0].get<double>(), 0.75 * red[0], 1e-6);
  EXPECT_NEAR(quarter[2].get<double>(), 0.25, 1e-6);
  EXPECT_EQ(format_hex_color(Rgb(float(middle[0].get<double>()), float(middle[1].get<double>()), float(middle[2].get<double>()))),
            "#bcbcbc");
}

TEST(KeyframeTrack, BadKeysAreErrorsAtTheKey) {
  try {
    std::vector<Keyframe> keys = {Keyframe{5, 1.0, SourceLocation{"a.json", 3, 7}}, Keyframe{5, 2.0, SourceLocation{"a.json", 4, 9}}};
    KeyframeTrack(std::move(keys), Interpolation::Linear);
    FAIL() << "repeated frame accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.where().line, 4);
    EXPECT_NE(error.message().find("increase"), std::string::npos) << error.message();
  }
  EXPECT_THROW(track({{1, 1.0}, {2, Json::array({1, 2})}}, Interpolation::Linear), Error);
  EXPECT_THROW(track({{1, Json::array({1, 2})}, {2, Json::array({1, 2, 3})}}, Interpolation::Linear), Error);
  EXPECT_THROW(track({{1, "#ff0000"}, {2, 0.5}}, Interpolation::Linear), Error);
  EXPECT_THROW(parse_interpolation("bezier", SourceLocation{}), Error);
}

}  // namespace
}  // namespace limner
