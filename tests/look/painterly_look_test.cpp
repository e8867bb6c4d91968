// The painterly look shaded directly at points whose geometry is known:
// thresholds, layers, stroke tiling and periodicity, light, depth cue, bump,
// sides, transmission, Kubelka–Munk strokes, determinism.
#include "look/painterly_look.h"

#include "core/json_document.h"
#include "pigment/builtin_paints.h"
#include "pigment/kubelka_munk.h"
#include "geometry/uv_projection.h"
#include "scene/builtin_meshes.h"
#include "texture/builtin_brushes.h"

#include "support/image_files.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>

namespace limner {
namespace {

// Pal's own model of the broken edge and the outline, from V·N at the point:
// the default source, the renderer's silhouette lines, is not known at a
// single shading point, so the style's `edge`/`source` default to "normal" here.
std::unique_ptr<PainterlyLook> make_look(const std::string& style_json) {
  nlohmann::json style = nlohmann::json::parse(style_json);
  nlohmann::json pal = {{"underpainting", {{"edge", "normal"}}}, {"outline", {{"source", "normal"}}}};
  pal.merge_patch(style);
  auto document = JsonDocument::parse_text(pal.dump(), "style.json");
  const Parameters params(document, JsonPointer());
  std::unique_ptr<Look> look = create_look("painterly", params, LookContext{}, params.location());
  auto* painterly = dynamic_cast<PainterlyLook*>(look.get());
  if (!painterly) throw std::logic_error("create_look(\"painterly\") made another look");
  look.release();
  return std::unique_ptr<PainterlyLook>(painterly);
}

// A point whose normal makes `angle_degrees` with the view direction V = +Z.
ShadingPoint point_at_view_angle(float angle_degrees, Vec2f uv = Vec2f(0.3f, 0.3f)) {
  ShadingPoint point;
  const float a = radians(angle_degrees);
  point.N = point.Ng = Vec3f(std::sin(a), 0.0f, std::cos(a));
  point.V = Vec3f::UnitZ();
  point.P = point.P_object = point.N;
  point.N_object = point.N;
  point.uv = uv;
  point.front_facing = true;
  point.distance = 4.0f;
  return point;
}

// A point on the built-in plane (2×2 in XZ, normal +Y, uv = ((x + 1)/2, (z + 1)/2)), seen from above.
struct PlanePoint {
  std::shared_ptr<const TriangleMesh> mesh = std::make_shared<TriangleMesh>(make_plane(2.0f, 1));
  Mat4f identity = Mat4f::Identity();
  ShadingPoint at(const Vec2f& uv) const {
    ShadingPoint point;
    point.P = point.P_object = Vec3f(2.0f * uv.x() - 1.0f, 0.0f, 2.0f * uv.y() - 1.0f);
    point.N = point.Ng = point.N_object = Vec3f::UnitY();
    point.V = Vec3f::UnitY();
    point.uv = uv;
    point.front_facing = true;
    point.distance = 5.0f;
    point.mesh = mesh.get();
    point.triangle = 0;
    point.object_to_world = &identity;
    return point;
  }
};

LightSample directional(const Vec3f& L, float intensity = 1.0f) {
  LightSample light;
  light.L = L.normalized();
  light.radiance = Rgb::Constant(intensity);
  light.visibility = 1.0f;
  return light;
}

ShadeResult shade(const PainterlyLook& look, const ShadingPoint& point, std::span<const LightSample> lights = {}) {
  // Every AOV asked for, in the order of aov_channels().
  const AovRequest every = AovRequest::every(AovLayout(look.aov_channels()));
  ShadeResult result;
  result.begin_aovs(&every);
  look.shade(point, lights, result);
  result.aovs = nullptr;  // the request ends here; its values stay
  return result;
}

// Offsets of AOVs in ShadeResult::aov_values when every AOV is asked for, by name.
int aov_offset(const Look& look, const std::string& name) {
  int offset = 0;
  for (const AovChannel& channel : look.aov_channels()) {
    if (channel.name == name) return offset;
    offset += channel.components();
  }
  ADD_FAILURE() << "no AOV " << name;
  return 0;
}

Rgb aov_color(const Look& look, const ShadeResult& result, const std::string& name) {
  const int o = aov_offset(look, name);
  return Rgb(result.aov_values[o], result.aov_values[o + 1], result.aov_values[o + 2]);
}

float aov_scalar(const Look& look, const ShadeResult& result, const std::string& name) {
  return result.aov_values[aov_offset(look, name)];
}

void expect_color_near(const Rgb& actual, const Rgb& expected, float tolerance, const std::string& what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " channel " << c;
}

// Strokes reduced to a regular grid: one brush, no jitter, no noise.
const char* kRegularStrokes = R"("strokes": {"tones": 0, "layers": 4, "brushes": ["builtin:round"], "opacity": 1, "size": 1,
    "noise": 0, "jitter": {"position": 0, "scale": 0, "rotation": 0, "color": 0}})";

TEST(PainterlyLook, WithoutStrokesOutlineOrNoiseExactlyTheUnderpaintingRemains) {
  const auto look = make_look(R"({"base_color": [0.8, 0.1, 0.1],
      "underpainting": {"color": [0.1, 0.3, 0.6], "noise": 0},
      "outline": {"opacity": 0}, "strokes": {"layers": 0}})");
  for (float angle : {0.0f, 30.0f, 60.0f, 69.0f}) {
    const ShadeResult result = shade(*look, point_at_view_angle(angle), std::vector<LightSample>{directional(Vec3f(1, 1, 1))});
    EXPECT_EQ(result.stack.coverage, 1.0f);
    const Rgb painted = composite(result.stack, Rgb(1.0f, 1.0f, 0.9f));
    expect_color_near(painted, Rgb(0.1f, 0.3f, 0.6f), 1e-7f, "angle " + std::to_string(angle));
  }
  // Partly opaque underpainting: blend(Cs, underpainting, opacity), the paper plays no part.
  const auto half = make_look(R"({"base_color": [0.8, 0.1, 0.1],
      "underpainting": {"color": [0.1, 0.3, 0.6], "opacity": 0.25, "noise": 0},
      "outline": {"opacity": 0}, "strokes": {"layers": 0}})");
  const ShadeResult result = shade(*half, point_at_view_angle(10.0f));
  expect_color_near(composite(result.stack, Rgb(0.3f, 0.3f, 0.3f)),
                    Rgb(0.8f, 0.1f, 0.1f) * 0.75f + Rgb(0.1f, 0.3f, 0.6f) * 0.25f, 1e-6f, "blend");
}

TEST(PainterlyLook, UnderpaintingStopsExactlyAtTheThresholdAngle) {
  for (float threshold : {70.0f, 45.0f, 85.0f}) {
    const auto look = make_look(R"({"underpainting": {"threshold": )" + std::to_string(threshold) +
                                R"(, "noise": 0}, "strokes": {"layers": 0}})");
    for (float delta : {-2.0f, -0.05f, 0.05f, 2.0f}) {
      const ShadeResult result = shade(*look, point_at_view_angle(threshold + delta));
      EXPECT_EQ(result.stack.coverage, delta < 0.0f ? 1.0f : 0.0f) << "threshold " << threshold << " + " << delta;
      if (delta > 0.0f) EXPECT_TRUE(result.stack.layers.empty());
    }
  }
}

TEST(PainterlyLook, UnderpaintingNoiseBreaksTheRim) {
  // With noise the threshold varies over the surface: at one view angle some points are painted, some not.
  const auto look = make_look(R"({"underpainting": {"threshold": 70, "noise": 10, "noise_scale": 0.1},
                                  "strokes": {"layers": 0}})");
  int painted = 0, bare = 0;
  for (int i = 0; i < 200; ++i) {
    ShadingPoint point = point_at_view_angle(70.0f);
    point.P_object = Vec3f(0.037f * i, 0.011f * i, 0.5f);
    (shade(*look, point).stack.coverage > 0.0f ? painted : bare)++;
  }
  EXPECT_GT(painted, 20);
  EXPECT_GT(bare, 20);
  // Well inside threshold − noise and beyond threshold + noise nothing varies.
  for (int i = 0; i < 50; ++i) {
    ShadingPoint inside = point_at_view_angle(59.0f), outside = point_at_view_angle(81.0f);
    inside.P_object = outside.P_object = Vec3f(0.037f * i, 0.011f * i, 0.5f);
    EXPECT_EQ(shade(*look, inside).stack.coverage, 1.0f);
    EXPECT_EQ(shade(*look, outside).stack.coverage, 0.0f);
  }
}

TEST(PainterlyLook, OutlineWhereViewDotNormalIsBelowItsThreshold) {
  const auto look = make_look(R"({"underpainting": {"threshold": 89, "noise": 0},
      "outline": {"color": [0, 0, 1], "opacity": 0.7, "threshold": 0.5, "noise": 0}, "strokes": {"layers": 0}})");
  // V·N = cos(angle): 0.5 at 60°.
  for (float angle : {10.0f, 59.9f, 60.1f, 80.0f}) {
    const ShadeResult result = shade(*look, point_at_view_angle(angle));
    const float expected = std::cos(radians(angle)) < 0.5f ? 0.7f : 0.0f;
    ASSERT_EQ(result.stack.layers.size(), 3u);
    EXPECT_EQ(result.stack.layers[2].opacity, expected) << "angle " << angle;
    EXPECT_EQ(aov_scalar(*look, result, "outline.alpha"), expected);
  }
}

TEST(PainterlyLook, StrokeLayerKTilesTextureSpaceKByK) {
  const auto look = make_look(std::string(R"({"underpainting": {"noise": 0}, "outline": {"opacity": 0}, )") +
                              kRegularStrokes + "}");
  const BrushImage round = make_builtin_brush("round", {});
  const PlanePoint plane;
  for (int k = 1; k <= 4; ++k)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        // At the centre of tile (i, j) of layer k only that tile's stroke reaches (size 1,
        // round reach < 0.5 + 1 tile), seen at its image centre.
        const Vec2f centre((float(i) + 0.5f) / float(k), (float(j) + 0.5f) / float(k));
        const ShadeResult result = shade(*look, plane.at(centre));
        EXPECT_NEAR(aov_scalar(*look, result, "layer" + std::to_string(k) + ".alpha"), round.sample(0.5f, 0.5f), 1e-5f)
            << "layer " << k << " tile " << i << "," << j;
        // A quarter tile to the right: the brush at s = 0.75.
        const ShadeResult off = shade(*look, plane.at(centre + Vec2f(0.25f / float(k), 0.0f)));
        EXPECT_NEAR(aov_scalar(*look, off, "layer" + std::to_string(k) + ".alpha"), round.sample(0.75f, 0.5f), 1e-5f)
            << "layer " << k << " tile " << i << "," << j;
      }
}

TEST(PainterlyLook, WithoutJitterLayerKRepeatsWithPeriodOneOverK) {
  const auto look = make_look(std::string(R"({"underpainting": {"noise": 0}, "outline": {"opacity": 0}, )") +
                              R"("strokes": {"tones": 0, "layers": 5, "brushes": ["builtin:flat"], "opacity": 0.8, "size": 1.6,
                                 "rotate": 30, "noise": 0, "jitter": {"position": 0, "scale": 0, "rotation": 0, "color": 0}}})");
  const PlanePoint plane;
  const std::vector<LightSample> lights = {directional(Vec3f(0.3f, 1.0f, 0.2f))};
  for (int k = 1; k <= 5; ++k) {
    const std::string alpha = "layer" + std::to_string(k) + ".alpha", color = "layer" + std::to_string(k) + ".color";
    const float period = 1.0f / float(k);
    int varied = 0;
    for (int n = 0; n < 40; ++n) {
      const Vec2f uv(0.013f + 0.0191f * float(n), 0.007f + 0.0233f * float(n % 17));
      const ShadeResult here = shade(*look, plane.at(uv), lights);
      for (const Vec2f& shift : {Vec2f(period, 0.0f), Vec2f(0.0f, period), Vec2f(-period, 2.0f * period)}) {
        const ShadeResult there = shade(*look, plane.at(uv + shift), lights);
        EXPECT_NEAR(aov_scalar(*look, there, alpha), aov_scalar(*look, here, alpha), 1e-5f) << "layer " << k;
        expect_color_near(aov_color(*look, there, color), aov_color(*look, here, color), 1e-5f, color);
      }
      // Not trivially periodic: half a period away differs somewhere.
      const ShadeResult half = shade(*look, plane.at(uv + Vec2f(0.5f * period, 0.0f)), lights);
      varied += std::abs(aov_scalar(*look, half, alpha) - aov_scalar(*look, here, alpha)) > 0.05f;
    }
    EXPECT_GT(varied, 5) << "layer " << k;
  }
}

TEST(PainterlyLook, StrokesWrapSeamlesslyRoundACylindricalProjection) {
  // Points just either side of the cylindrical projection's seam (s = 0 ≡ 1) see the same strokes
  // when s wraps (the default); without wrapping the tiles on either side are unrelated.
  auto look_with = [](const std::string& wrap) {
    return make_look(R"({"uv": {"projection": "cylindrical", "scale": [3, 1], "wrap": ")" + wrap + R"("},
        "underpainting": {"noise": 0}, "outline": {"opacity": 0},
        "strokes": {"tones": 0, "layers": 4, "noise": 0, "size": 1.5}})");
  };
  const auto wrapping = look_with("s"), cut = look_with("none");
  const auto mesh = std::make_shared<const TriangleMesh>(make_cylinder(0.5f, 2.0f, 48, 4, true));
  ObjectDesc desc;
  desc.name = "column";
  PreparedObject object;
  object.desc = &desc;
  object.render_mesh = mesh;
  wrapping->prepare(object);
  cut->prepare(object);
  const ProjectionFrame frame = projection_frame(Vec3f::UnitY());
  auto at = [&](float phi, float y) {
    ShadingPoint point;
    const Vec3f outward = std::cos(phi) * frame.reference + std::sin(phi) * frame.quarter;
    point.P = point.P_object = 0.5f * outward + y * Vec3f::UnitY();
    point.N = point.Ng = point.N_object = point.V = outward;
    return point;
  };
  const std::vector<LightSample> lights = {directional(Vec3f(0.2f, 1.0f, 0.3f))};
  int differs = 0;
  for (int n = 0; n < 30; ++n) {
    const float y = -0.95f + 0.065f * float(n);
    for (int k = 1; k <= 4; ++k) {
      const std::string alpha = "layer" + std::to_string(k) + ".alpha";
      const float before = aov_scalar(*wrapping, shade(*wrapping, at(-1e-5f, y), lights), alpha);
      const float after = aov_scalar(*wrapping, shade(*wrapping, at(1e-5f, y), lights), alpha);
      EXPECT_NEAR(before, after, 5e-3f) << alpha << " at y " << y;
      const float cut_before = aov_scalar(*cut, shade(*cut, at(-1e-5f, y), lights), alpha);
      const float cut_after = aov_scalar(*cut, shade(*cut, at(1e-5f, y), lights), alpha);
      differs += std::abs(cut_before - cut_after) > 0.05f;
    }
  }
  EXPECT_GT(differs, 10);
}

TEST(PainterlyLook, JitterBreaksThePeriodAndTheSeedChangesIt) {
  auto with = [](const std::string& extra) {
    return make_look(R"({"underpainting": {"noise": 0}, "outline": {"opacity": 0},
        "strokes": {"tones": 0, "layers": 3, "noise": 0})" + extra + "}");
  };
  const auto a = with(""), b = with(""), reseeded = with(R"(, "seed": 7)");
  const PlanePoint plane;
  const std::vector<LightSample> lights = {directional(Vec3f(0, 1, 0))};
  int differs_from_period = 0, differs_from_seed = 0;
  for (int n = 0; n < 60; ++n) {
    const Vec2f uv(0.011f + 0.0157f * float(n), 0.5f + 0.3f * std::sin(float(n)));
    const ShadeResult ra = shade(*a, plane.at(uv), lights), rb = shade(*b, plane.at(uv), lights);
    // Determinism: two looks from the same parameters agree bit for bit.
    ASSERT_EQ(ra.aov_values, rb.aov_values);
    ASSERT_EQ(composite(ra.stack, Rgb::Ones()).matrix(), composite(rb.stack, Rgb::Ones()).matrix());
    const ShadeResult shifted = shade(*a, plane.at(uv + Vec2f(1.0f / 3.0f, 0.0f)), lights);
    differs_from_period += std::abs(aov_scalar(*a, shifted, "layer3.alpha") - aov_scalar(*a, ra, "layer3.alpha")) > 1e-3f;
    const ShadeResult other = shade(*reseeded, plane.at(uv), lights);
    differs_from_seed += std::abs(aov_scalar(*a, other, "layer3.alpha") - aov_scalar(*a, ra, "layer3.alpha")) > 1e-3f;
  }
  EXPECT_GT(differs_from_period, 10);
  EXPECT_GT(differs_from_seed, 10);
}

TEST(PainterlyLook, StrokeColoursFollowTheLightFromShadowThroughBaseToDiffuse) {
  const auto look = make_look(std::string(R"({"base_color": [0.5, 0.2, 0.1], "diffuse_color": [1, 0.9, 0.6],
      "shadow_color": [0.05, 0.05, 0.2], "underpainting": {"noise": 0}, "outline": {"opacity": 0}, )") +
                              kRegularStrokes + "}");
  const PlanePoint plane;
  const ShadingPoint point = plane.at(Vec2f(0.5f, 0.5f));  // the centre of layer 1's stroke
  auto stroke_color = [&](const std::vector<LightSample>& lights) { return aov_color(*look, shade(*look, point, lights), "layer1.color"); };
  expect_color_near(stroke_color({}), Rgb(0.05f, 0.05f, 0.2f), 1e-6f, "no light: shadow colour");
  expect_color_near(stroke_color({directional(Vec3f(0, 1, 0))}), Rgb(1.0f, 0.9f, 0.6f), 1e-6f, "full light: diffuse colour");
  // N·L = cos 60° = ½: the base colour.
  expect_color_near(stroke_color({directional(Vec3f(std::sin(radians(60.0f)), std::cos(radians(60.0f)), 0))}),
                    Rgb(0.5f, 0.2f, 0.1f), 1e-5f, "half light: base colour");
  // Two lights of ¼ each add up (the illuminance loop over all lights).
  expect_color_near(stroke_color({directional(Vec3f(0, 1, 0), 0.25f), directional(Vec3f(0, 1, 0), 0.25f)}),
                    Rgb(0.5f, 0.2f, 0.1f), 1e-5f, "two lights");
  // A shadowed light contributes nothing; an ambient light adds its radiance.
  LightSample shadowed = directional(Vec3f(0, 1, 0));
  shadowed.visibility = 0.0f;
  LightSample ambient;
  ambient.ambient = true;
  ambient.radiance = Rgb::Constant(0.5f);
  expect_color_near(stroke_color({shadowed, ambient}), Rgb(0.5f, 0.2f, 0.1f), 1e-5f, "shadow + ambient");
}

TEST(PainterlyLook, ColourJitterVariesStrokesAroundTheLitColour) {
  const PlanePoint plane;
  const std::vector<LightSample> lights = {directional(Vec3f(std::sin(radians(60.0f)), 0.5f, 0))};
  // uv scaled so that layer 1 has many tiles: each tile centre shows its own stroke's colour.
  const auto tiled = make_look(R"({"base_color": [0.5, 0.5, 0.5], "underpainting": {"noise": 0}, "uv": {"scale": 8},
      "outline": {"opacity": 0}, "strokes": {"tones": 0, "layers": 1, "brushes": ["builtin:round"], "size": 1, "noise": 0,
      "jitter": {"position": 0, "scale": 0, "rotation": 0, "color": 0.2}}})");
  float low = 1.0f, high = 0.0f;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const Rgb c = aov_color(*tiled, shade(*tiled, plane.at(Vec2f((i + 0.5f) / 8, (j + 0.5f) / 8)), lights), "layer1.color");
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_GE(c[ch], 0.5f * 0.8f - 1e-5f);
        EXPECT_LE(c[ch], 0.5f * 1.2f + 1e-5f);
        low = std::min(low, c[ch]);
        high = std::max(high, c[ch]);
      }
    }
  EXPECT_GT(high - low, 0.1f);
}

TEST(PainterlyLook, DiscreteTonesGiveEachStrokeOneOfTheLevelsWithoutBias) {
  // tones 3: light levels 0, ½, 1 (shadow, base, diffuse colour). At E = 0.3 a stroke takes level 0
  // or ½, level ½ with probability 0.6, so that strokes average to E.
  const auto look = make_look(R"({"base_color": [0.5, 0.2, 0.1], "diffuse_color": [1, 0.9, 0.6],
      "shadow_color": [0.05, 0.05, 0.2], "underpainting": {"noise": 0}, "uv": {"scale": 16},
      "outline": {"opacity": 0}, "strokes": {"tones": 3, "layers": 1, "brushes": ["builtin:round"], "size": 1,
      "noise": 0, "jitter": {"position": 0, "scale": 0, "rotation": 0, "color": 0}}})");
  const PlanePoint plane;
  const std::vector<LightSample> lights = {directional(Vec3f(std::sqrt(1.0f - 0.09f), 0.3f, 0.0f))};
  int at_base = 0, at_shadow = 0;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const Rgb c = aov_color(*look, shade(*look, plane.at(Vec2f((i + 0.5f) / 16, (j + 0.5f) / 16)), lights), "layer1.color");
      if (c.isApprox(Rgb(0.5f, 0.2f, 0.1f), 1e-5f)) ++at_base;
      else if (c.isApprox(Rgb(0.05f, 0.05f, 0.2f), 1e-5f)) ++at_shadow;
      else ADD_FAILURE() << "tile " << i << "," << j << " has colour " << c.transpose();
    }
  EXPECT_EQ(at_base + at_shadow, 256);
  EXPECT_NEAR(float(at_base) / 256.0f, 0.6f, 0.1f);
}

TEST(PainterlyLook, FinalStrokeOpacityIsStrokeOpacityTimesUnderpaintingOpacity) {
  const auto look = make_look(R"({"underpainting": {"opacity": 0.5, "noise": 0}, "outline": {"opacity": 0},
      "strokes": {"tones": 0, "layers": 1, "brushes": ["builtin:round"], "opacity": 0.6, "size": 1, "noise": 0,
      "jitter": {"position": 0, "scale": 0, "rotation": 0, "color": 0}}})");
  const PlanePoint plane;
  const BrushImage round = make_builtin_brush("round", {});
  const ShadeResult result = shade(*look, plane.at(Vec2f(0.5f, 0.5f)));
  EXPECT_NEAR(aov_scalar(*look, result, "layer1.alpha"), 0.6f * 0.5f * round.sample(0.5f, 0.5f), 1e-6f);
}

TEST(PainterlyLook, SingleSidedBackFacesAreNotPaintedDoubleSidedUseTheFlippedNormal) {
  ShadingPoint back = point_at_view_angle(20.0f);
  back.N = back.Ng = -back.N;  // the surface faces away from the viewer
  back.front_facing = false;
  const auto single = make_look(R"({"sides": "single", "underpainting": {"noise": 0}, "strokes": {"layers": 0}})");
  EXPECT_EQ(shade(*single, back).stack.coverage, 0.0f);
  const auto both = make_look(R"({"sides": "double", "underpainting": {"noise": 0}, "strokes": {"layers": 0}})");
  EXPECT_EQ(shade(*both, back).stack.coverage, 1.0f);
  // The flipped normal makes 20° with V: inside a 30° threshold, outside a 15° one.
  const auto narrow = make_look(R"({"underpainting": {"threshold": 15, "noise": 0}, "strokes": {"layers": 0}})");
  EXPECT_EQ(shade(*narrow, back).stack.coverage, 0.0f);
  const auto wide = make_look(R"({"underpainting": {"threshold": 30, "noise": 0}, "strokes": {"layers": 0}})");
  EXPECT_EQ(shade(*wide, back).stack.coverage, 1.0f);
}

TEST(PainterlyLook, TransmittedLightFromBehindOnlyWithTransmission) {
  auto look_with = [](float transmission) {
    return make_look(R"({"base_color": [0.5, 0.5, 0.5], "diffuse_color": [1, 1, 1], "shadow_color": [0, 0, 0],
        "transmission": )" + std::to_string(transmission) + R"(, "underpainting": {"noise": 0},
        "outline": {"opacity": 0}, "strokes": {"tones": 0, "layers": 1, "brushes": ["builtin:round"], "size": 1, "noise": 0,
        "jitter": {"position": 0, "scale": 0, "rotation": 0, "color": 0}}})");
  };
  const PlanePoint plane;
  const ShadingPoint point = plane.at(Vec2f(0.5f, 0.5f));
  // A light below the plane, shining up through it: the renderer gives it visibility 0.
  LightSample behind = directional(Vec3f(0, -1, 0));
  behind.visibility = 0.0f;
  const std::vector<LightSample> lights = {behind};
  const auto opaque = look_with(0.0f), thin = look_with(0.5f);
  expect_color_near(aov_color(*opaque, shade(*opaque, point, lights), "layer1.color"), Rgb::Zero(), 1e-6f, "no transmission");
  // E = 0.5 · |N·L| = 0.5: the base colour.
  expect_color_near(aov_color(*thin, shade(*thin, point, lights), "layer1.color"), Rgb::Constant(0.5f), 1e-5f, "transmitted");
}

TEST(PainterlyLook, DepthCueShiftsColoursAndThinsStrokeLayersWithDistance) {
  const auto look = make_look(std::string(R"({"underpainting": {"color": [0.2, 0.4, 0.1], "noise": 0},
      "outline": {"opacity": 0}, "depth_cue": {"color": [0.7, 0.75, 0.9], "near": 10, "far": 30,
      "fewer_strokes": true, "far_layers": 1}, )") + kRegularStrokes + "}");
  const PlanePoint plane;
  auto at_distance = [&](float distance, const Vec2f& uv = Vec2f(0.5f, 0.5f)) {
    ShadingPoint point = plane.at(uv);
    point.distance = distance;
    return shade(*look, point, std::vector<LightSample>{directional(Vec3f(0, 1, 0))});
  };
  const ShadeResult near = at_distance(5.0f), middle = at_distance(20.0f), far = at_distance(40.0f);
  expect_color_near(aov_color(*look, near, "underpainting.color"), Rgb(0.2f, 0.4f, 0.1f), 1e-6f, "near");
  expect_color_near(aov_color(*look, middle, "underpainting.color"), Rgb(0.45f, 0.575f, 0.5f), 1e-5f, "half way");
  expect_color_near(aov_color(*look, far, "underpainting.color"), Rgb(0.7f, 0.75f, 0.9f), 1e-6f, "far");
  expect_color_near(aov_color(*look, far, "layer1.color"), Rgb(0.7f, 0.75f, 0.9f), 1e-6f, "far strokes");
  // Fewer strokes: all four layers near, layers 1–2.5 half way (allowed = 4 − ½·3), only layer 1 far.
  // Each layer is looked at in the middle of its first tile, where one stroke alone is seen.
  for (int k = 1; k <= 4; ++k) {
    const std::string alpha = "layer" + std::to_string(k) + ".alpha";
    const Vec2f centre = Vec2f::Constant(0.5f / float(k));
    const float full = aov_scalar(*look, at_distance(5.0f, centre), alpha);
    EXPECT_GT(full, 0.5f) << alpha;
    EXPECT_NEAR(aov_scalar(*look, at_distance(20.0f, centre), alpha), full * clamp01(2.5f - float(k - 1)), 1e-5f) << alpha;
    EXPECT_NEAR(aov_scalar(*look, at_distance(40.0f, centre), alpha), k == 1 ? full : 0.0f, 1e-6f) << alpha;
  }
}

TEST(PainterlyLook, BumpTiltsTheNormalDownTheStrokesSlopesAndRelightsThem) {
  // A brush whose alpha is a cone, 1 − 2r (r from the image centre, in image widths), as a 16-bit PNG:
  // a stroke of size 1 on layer 1 is a height field of slope 2 per tile, falling away from its centre.
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("limner-painterly-bump-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string cone = (folder / "cone.png").string();
  {
    constexpr int size = 256;
    std::vector<uint16_t> pixels(size * size);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const float r = std::hypot((x + 0.5f) / size - 0.5f, (y + 0.5f) / size - 0.5f);
        pixels[y * size + x] = uint16_t(std::lround(65535.0f * std::max(0.0f, 1.0f - 2.0f * r)));
      }
    ASSERT_TRUE(testing::write_png16_file(cone, size, size, pixels));
  }
  auto look_with = [&](float strength) {
    return make_look(R"({"base_color": [0.5, 0.5, 0.5], "diffuse_color": [1, 1, 1], "shadow_color": [0, 0, 0],
        "underpainting": {"noise": 0}, "outline": {"opacity": 0}, "bump": {"strength": )" +
                     std::to_string(strength) + R"(}, "strokes": {"tones": 0, "layers": 1, "brushes": [")" + cone +
                     R"("], "size": 1, "opacity": 1, "noise": 0, "jitter": {"position": 0, "scale": 0, "rotation": 0, "color": 0}}})");
  };
  const float strength = 0.05f;
  const auto flat = look_with(0.0f), bumped = look_with(strength);
  const PlanePoint plane;
  const int n = aov_offset(*bumped, "painterly_N");
  // On the left flank (−X) the paint rises towards +X, so N' = normalize(N − strength·2·X) tilts
  // towards −X; on the right flank towards +X; in front of and behind the centre, along ∓Z.
  const Vec3f expected_left = (Vec3f::UnitY() - strength * 2.0f * Vec3f::UnitX()).normalized();
  for (const Vec2f& offset : {Vec2f(-0.2f, 0.0f), Vec2f(0.2f, 0.0f), Vec2f(0.0f, -0.2f), Vec2f(0.0f, 0.2f)}) {
    const ShadingPoint point = plane.at(Vec2f(0.5f, 0.5f) + offset);
    const ShadeResult r0 = shade(*flat, point), r1 = shade(*bumped, point);
    EXPECT_EQ(Vec3f(r0.aov_values[n], r0.aov_values[n + 1], r0.aov_values[n + 2]), Vec3f::UnitY());
    const Vec3f N(r1.aov_values[n], r1.aov_values[n + 1], r1.aov_values[n + 2]);
    const Vec3f direction(offset.x() / 0.2f, 0.0f, offset.y() / 0.2f);  // away from the centre
    EXPECT_NEAR(N.dot(direction), -expected_left.x(), 2e-3f) << "offset " << offset.transpose();
    EXPECT_NEAR(N.y(), expected_left.y(), 2e-3f) << "offset " << offset.transpose();
  }
  // The lighting is recomputed with N': lit from +X at a grazing angle, the right flank (turned
  // towards the light) gets brighter strokes and the left flank darker ones.
  const std::vector<LightSample> lights = {directional(Vec3f(1.0f, 0.3f, 0.0f))};
  for (float side : {-1.0f, 1.0f}) {
    const ShadingPoint point = plane.at(Vec2f(0.5f + 0.2f * side, 0.5f));
    const float before = aov_color(*flat, shade(*flat, point, lights), "layer1.color")[0];
    const float after = aov_color(*bumped, shade(*bumped, point, lights), "layer1.color")[0];
    const Vec3f L = Vec3f(1.0f, 0.3f, 0.0f).normalized();
    const Vec3f N_side = (Vec3f::UnitY() + side * strength * 2.0f * Vec3f::UnitX()).normalized();
    EXPECT_NEAR(before, L.dot(Vec3f::UnitY()), 1e-4f);  // E < ½: the ramp from shadow (0) to base (½) is E itself
    EXPECT_NEAR(after, L.dot(N_side), 2e-3f) << "side " << side;
  }
  std::filesystem::remove_all(folder);
}

TEST(PainterlyLook, KubelkaMunkStrokesMixPigments) {
  const auto look = make_look(R"({"compositing": "km", "base_paint": "french_ultramarine",
      "diffuse_paint": "hansa_yellow", "shadow_paint": "french_ultramarine", "underpainting": {"noise": 0},
      "outline": {"opacity": 0}, "strokes": {"tones": 0, "layers": 1, "brushes": ["builtin:round"], "opacity": 1, "size": 1,
      "thickness": 2, "noise": 0, "jitter": {"position": 0, "scale": 0, "rotation": 0, "color": 0}}})");
  const PlanePoint plane;
  // N·L = 0.75: half way between base (ultramarine) and diffuse (hansa yellow) on the tone ramp.
  const std::vector<LightSample> lights = {directional(Vec3f(std::sqrt(1.0f - 0.5625f), 0.75f, 0.0f))};
  const ShadeResult result = shade(*look, plane.at(Vec2f(0.5f, 0.5f)), lights);
  ASSERT_EQ(result.stack.compositing, Compositing::KubelkaMunk);
  ASSERT_EQ(result.stack.layers.size(), 2u);  // the opaque ground (base, underpainting, outline), then the strokes
  const Paint* yellow = find_builtin_paint("hansa_yellow");
  const Paint* blue = find_builtin_paint("french_ultramarine");
  const PaintLayer& strokes = result.stack.layers[1];
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(strokes.K[c], 0.5f * (yellow->K[c] + blue->K[c]), 1e-5f);
    EXPECT_NEAR(strokes.S[c], 0.5f * (yellow->S[c] + blue->S[c]), 1e-5f);
  }
  const float alpha = make_builtin_brush("round", {}).sample(0.5f, 0.5f);
  EXPECT_NEAR(strokes.thickness, 2.0f * alpha, 1e-5f);
  // Yellow and blue pigment mixed make green (subtractive mixing), which blending colours cannot.
  const Rgb R = km_reflectance_infinite(strokes.K, strokes.S);
  EXPECT_GT(R[1], R[0]);
  EXPECT_GT(R[1], R[2]);
  // The ground is opaque and of the blended colour under the strokes.
  const KmLayer ground = km_layer(result.stack.layers[0].K, result.stack.layers[0].S, result.stack.layers[0].thickness);
  EXPECT_LT(ground.T.maxCoeff(), 1e-6f);
}

TEST(PainterlyLook, ReportsItsAovChannels) {
  const auto look = make_look(R"({"strokes": {"tones": 0, "layers": 2}})");
  std::vector<std::string> names;
  for (const AovChannel& channel : look->aov_channels()) names.push_back(channel.name);
  EXPECT_EQ(names, (std::vector<std::string>{"painterly_uv", "painterly_N", "underpainting.alpha", "underpainting.color",
                                              "outline.alpha", "outline.color", "layer1.alpha", "layer1.color",
                                              "layer2.alpha", "layer2.color"}));
  const ShadeResult result = shade(*look, point_at_view_angle(10.0f, Vec2f(0.25f, 0.75f)));
  EXPECT_EQ(result.aov_values[0], 0.25f);
  EXPECT_EQ(result.aov_values[1], 0.75f);
}

}  // namespace
}  // namespace limner

namespace limner {
namespace {

// The preview's layer breakdown indexes the stack by layer_names(): every
// compositing and outline placement must name exactly the layers it stacks.
TEST(PainterlyLook, LayerNamesMatchTheStackShadeMakes) {
  for (const char* style : {R"({"strokes": {"layers": 3}})", R"({"strokes": {"layers": 3}, "outline": {"above_strokes": true}})",
                            R"({"strokes": {"layers": 2}, "compositing": "km"})", R"({"strokes": {"layers": 0}})"}) {
    const auto look = make_look(style);
    const ShadeResult result = shade(*look, point_at_view_angle(20.0f), std::vector<LightSample>{directional(Vec3f(0, 0, 1))});
    EXPECT_EQ(result.stack.layers.size(), look->layer_names().size()) << style;
  }
}

}  // namespace
}  // namespace limner
