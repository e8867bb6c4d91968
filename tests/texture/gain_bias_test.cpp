// Bias and gain (Perlin & Hoffert 1989) against their defining identities.
#include "texture/gain_bias.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

const float kParameters[] = {0.05f, 0.2f, 0.35f, 0.5f, 0.65f, 0.8f, 0.95f};

TEST(GainBias, HalfIsIdentity) {
  for (float t = 0.0f; t <= 1.0f; t += 0.01f) {
    EXPECT_FLOAT_EQ(bias(t, 0.5f), t);
    EXPECT_NEAR(gain(t, 0.5f), t, 1e-6f);
  }
}

TEST(GainBias, BiasAtHalfIsB) {
  for (float b : kParameters) EXPECT_NEAR(bias(0.5f, b), b, 1e-6f) << b;
}

TEST(GainBias, GainAtHalfIsHalf) {
  for (float g : kParameters) EXPECT_NEAR(gain(0.5f, g), 0.5f, 1e-6f) << g;
}

TEST(GainBias, EndpointsFixed) {
  for (float p : kParameters) {
    EXPECT_EQ(bias(0.0f, p), 0.0f) << p;
    EXPECT_EQ(bias(1.0f, p), 1.0f) << p;
    EXPECT_EQ(gain(0.0f, p), 0.0f) << p;
    EXPECT_EQ(gain(1.0f, p), 1.0f) << p;
  }
}

TEST(GainBias, Monotone) {
  for (float p : kParameters) {
    float previous_bias = bias(0.0f, p), previous_gain = gain(0.0f, p);
    for (int i = 1; i <= 1000; ++i) {
      const float t = i / 1000.0f;
      EXPECT_GE(bias(t, p), previous_bias) << "b=" << p << " t=" << t;
      EXPECT_GE(gain(t, p), previous_gain) << "g=" << p << " t=" << t;
      previous_bias = bias(t, p);
      previous_gain = gain(t, p);
    }
  }
}

TEST(GainBias, GainSymmetric) {
  for (float g : kParameters)
    for (float t = 0.0f; t <= 1.0f; t += 0.013f) EXPECT_NEAR(gain(1.0f - t, g), 1.0f - gain(t, g), 1e-5f);
}

TEST(GainBias, MatchesClosedForm) {
  // bias_b(t) = t^(ln b / ln ½): b = 0.25 gives exponent 2, b = 1/√2 gives ½.
  EXPECT_NEAR(bias(0.3f, 0.25f), 0.09f, 1e-6f);
  EXPECT_NEAR(bias(0.36f, std::sqrt(0.5f)), 0.6f, 1e-6f);
  // gain_g with 1 − g = 0.25 squares 2t: gain(0.2, 0.75) = (0.4)^2 / 2, gain(0.8, 0.75) = 1 − that.
  EXPECT_NEAR(gain(0.2f, 0.75f), 0.08f, 1e-6f);
  EXPECT_NEAR(gain(0.8f, 0.75f), 0.92f, 1e-6f);
}

TEST(GainBias, GainAboveHalfSharpens) {
  // g > ½ pushes values away from the middle, g < ½ towards it.
  EXPECT_LT(gain(0.3f, 0.8f), 0.3f);
  EXPECT_GT(gain(0.7f, 0.8f), 0.7f);
  EXPECT_GT(gain(0.3f, 0.2f), 0.3f);
  EXPECT_LT(gain(0.7f, 0.2f), 0.7f);
}

TEST(GainBias, ClampsOutOfRange) {
  EXPECT_EQ(bias(-0.5f, 0.3f), 0.0f);
  EXPECT_EQ(bias(1.5f, 0.3f), 1.0f);
  EXPECT_EQ(gain(-2.0f, 0.7f), 0.0f);
  EXPECT_EQ(gain(3.0f, 0.7f), 1.0f);
  for (float p : {0.0f, 1.0f, -1.0f, 2.0f})
    for (float t = 0.0f; t <= 1.0f; t += 0.1f) {
      const float b = bias(t, p), g = gain(t, p);
      EXPECT_TRUE(std::isfinite(b) && b >= 0.0f && b <= 1.0f) << "b=" << p << " t=" << t << " -> " << b;
      EXPECT_TRUE(std::isfinite(g) && g >= 0.0f && g <= 1.0f) << "g=" << p << " t=" << t << " -> " << g;
    }
  // At the clamped extremes the curves are (nearly) steps.
  EXPECT_LT(bias(0.5f, 0.0f), 1e-5f);
  EXPECT_GT(bias(0.5f, 1.0f), 1.0f - 1e-5f);
}

TEST(GainBias, ApplyIsGainOfBias) {
  const GainBias curve{0.7f, 0.3f};
  EXPECT_FALSE(curve.is_identity());
  for (float t = 0.0f; t <= 1.0f; t += 0.05f) EXPECT_FLOAT_EQ(curve.apply(t), gain(bias(t, 0.3f), 0.7f));
  // The order matters: gain∘bias differs from bias∘gain.
  EXPECT_GT(std::abs(curve.apply(0.2f) - bias(gain(0.2f, 0.7f), 0.3f)), 1e-3f);
  const GainBias identity;
  EXPECT_TRUE(identity.is_identity());
  for (float t = 0.0f; t <= 1.0f; t += 0.05f) EXPECT_NEAR(identity.apply(t), t, 1e-6f);
}

}  // namespace
}  // namespace limner
