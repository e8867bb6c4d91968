// Paints: Curtis' built-in table against the shared reference file, the
// over-white/over-black inversion (Curtis et al. 1997 §5), the scene's paint
// values and the swatch chart's documented layout.
#include "support/test_paths.h"
#include "pigment/paint.h"

#include "core/json_document.h"
#include "core/parameters.h"
#include "pigment/builtin_paints.h"
#include "pigment/kubelka_munk.h"
#include "pigment/paint_library.h"
#include "pigment/swatch_chart.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace limner {
namespace {

// Runs `action`, expecting a BadInput Error whose message contains every one of `fragments`.
Error expect_input_error(const std::function<void()>& action, std::initializer_list<std::string> fragments) {
  try {
    action();
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    for (const std::string& fragment : fragments) {
      EXPECT_NE(error.message().find(fragment), std::string::npos)
          << "message \"" << error.message() << "\" lacks \"" << fragment << "\"";
    }
    return error;
  }
  ADD_FAILURE() << "no error thrown";
  return Error(ErrorKind::BadInput, {}, "");
}

void expect_rgb_relative(const Rgb& actual, const Rgb& expected, double relative, const std::string& what) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], relative * std::abs(expected[c])) << what << " channel " << c;
  }
}

// ---- built-in table ----

TEST(BuiltinPaints, MatchCurtisReferenceFile) {
  const std::filesystem::path file = testing::source_dir() / "tests/data/curtis_pigments.json";
  std::ifstream stream(file);
  const nlohmann::json reference = nlohmann::json::parse(stream);
  const nlohmann::json& pigments = reference.at("pigments");
  EXPECT_EQ(builtin_paints().size(), pigments.size());
  for (const auto& [name, value] : pigments.items()) {
    const Paint* paint = find_builtin_paint(name);
    ASSERT_NE(paint, nullptr) << name << " is not built in";
    for (int c = 0; c < 3; ++c) {
      EXPECT_FLOAT_EQ(paint->K[c], value.at("K").at(c).get<float>()) << name << " K channel " << c;
      EXPECT_FLOAT_EQ(paint->S[c], value.at("S").at(c).get<float>()) << name << " S channel " << c;
    }
  }
}

TEST(BuiltinPaints, FindByName) {
  ASSERT_NE(find_builtin_paint("indian_red"), nullptr);
  EXPECT_EQ(find_builtin_paint("indian_red")->name, "indian_red");
  EXPECT_EQ(find_builtin_paint("Indian Red"), nullptr);
  EXPECT_EQ(find_builtin_paint(""), nullptr);
}

// ---- inversion from appearance ----

TEST(PaintFromAppearance, RecoversCurtisPaints) {
  for (const Paint& paint : builtin_paints()) {
    const KmLayer unit = km_layer(paint.K, paint.S, 1.0f);
    const Rgb over_white = km_over_paper(unit, Rgb::Ones());
    const Rgb over_black = km_over_paper(unit, Rgb::Zero());
    const Paint recovered = paint_from_appearance(paint.name, over_white, over_black, {});
    EXPECT_EQ(recovered.name, paint.name);
    expect_rgb_relative(recovered.K, paint.K, 1e-4, paint.name + " K");
    expect_rgb_relative(recovered.S, paint.S, 1e-4, paint.name + " S");
  }
}

TEST(PaintFromAppearance, ReproducesTheGivenColours) {
  const Rgb over_white(0.8f, 0.5f, 0.2f);
  const Rgb over_black(0.1f, 0.05f, 0.15f);
  const Paint paint = paint_from_appearance("custom", over_white, over_black, {});
  for (int c = 0; c < 3; ++c) {
    EXPECT_GE(paint.K[c], 0.0f);
    EXPECT_GT(paint.S[c], 0.0f);
  }
  const KmLayer unit = km_layer(paint.K, paint.S, 1.0f);
  expect_rgb_relative(km_over_paper(unit, Rgb::Ones()), over_white, 1e-5, "over white");
  expect_rgb_relative(km_over_paper(unit, Rgb::Zero()), over_black, 1e-5, "over black");
}

TEST(PaintFromAppearance, RejectsImpossibleColours) {
  const SourceLocation where{"scene.json", 7, 3, "paints.mud"};
  const Error darker = expect_input_error(
      [&] { paint_from_appearance("mud", Rgb(0.5f, 0.5f, 0.5f), Rgb(0.2f, 0.6f, 0.2f), where); },
      {"mud", "channel G"});
  EXPECT_EQ(darker.where().line, 7);
  EXPECT_EQ(darker.where().path, "paints.mud");
  expect_input_error([&] { paint_from_appearance("equal", Rgb(0.5f, 0.5f, 0.5f), Rgb(0.5f, 0.2f, 0.2f), where); },
                     {"channel R"});
  expect_input_error([&] { paint_from_appearance("black", Rgb(0.5f, 0.5f, 0.5f), Rgb(0.2f, 0.2f, 0.0f), where); },
                     {"channel B"});
  expect_input_error([&] { paint_from_appearance("white", Rgb(1.0f, 0.5f, 0.5f), Rgb(0.2f, 0.2f, 0.2f), where); },
                     {"channel R"});
  expect_input_error(
      [&] { paint_from_appearance("nan", Rgb(0.5f, std::nanf(""), 0.5f), Rgb(0.2f, 0.2f, 0.2f), where); },
      {"channel G"});
}

// ---- paint library ----

Parameters parse(const std::string& text) {
  return Parameters(JsonDocument::parse_text(text, "scene.json"), JsonPointer());
}

TEST(PaintLibrary, ResolvesBuiltinByName) {
  const PaintLibrary library;
  const Parameters layer = parse(R"({"paint": "cerulean_blue"})");
  const Paint paint = library.resolve(layer, "paint");
  EXPECT_EQ(paint.name, "cerulean_blue");
  EXPECT_FLOAT_EQ(paint.K[0], 1.52f);
  EXPECT_FLOAT_EQ(paint.S[2], 0.40f);
  EXPECT_EQ(library.names().size(), 12u);
}

TEST(PaintLibrary, UnknownNameSuggestsAndLists) {
  const PaintLibrary library;
  const Parameters layer = parse("{\n  \"paint\": \"indan_red\"\n}");
  const Error error = expect_input_error([&] { library.resolve(layer, "paint"); },
                                         {"indan_red", "did you mean 'indian_red'", "quinacridone_rose",
                                          "interference_lilac"});
  EXPECT_EQ(error.where().file, "scene.json");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().path, "paint");
}

TEST(PaintLibrary, ResolvesCoefficientObject) {
  const PaintLibrary library;
  const Parameters style = parse(R"({"layer": {"paint": {"K": [0.1, 0.2, 0.3], "S": [0.0, 0.5, 1]}}})");
  const Parameters layer = style.child("layer");
  const Paint paint = library.resolve(layer, "paint");
  EXPECT_EQ(paint.name, "layer.paint");
  EXPECT_FLOAT_EQ(paint.K[1], 0.2f);
  EXPECT_FLOAT_EQ(paint.S[0], 0.0f);
  EXPECT_FLOAT_EQ(paint.S[2], 1.0f);
}

TEST(PaintLibrary, ResolvesAppearanceObject) {
  const PaintLibrary library;
  // Hex colours are sRGB; arrays are linear.
  const Parameters layer = parse(R"({"paint": {"over_white": "#cc8040", "over_black": [0.05, 0.02, 0.01]}})");
  const Paint paint = library.resolve(layer, "paint");
  const KmLayer unit = km_layer(paint.K, paint.S, 1.0f);
  const Rgb expected_white = srgb_to_linear(Rgb(0xcc / 255.0f, 0x80 / 255.0f, 0x40 / 255.0f));
  expect_rgb_relative(km_over_paper(unit, Rgb::Ones()), expected_white, 1e-4, "over white");
  expect_rgb_relative(km_over_paper(unit, Rgb::Zero()), Rgb(0.05f, 0.02f, 0.01f), 1e-4, "over black");
}

TEST(PaintLibrary, RejectsBadPaintObjects) {
  const PaintLibrary library;
  const auto resolve = [&](const std::string& text) { library.resolve(parse(text), "paint"); };
  expect_input_error([&] { resolve(R"({"paint": {"K": [1, 1, 1], "S": [1, 1, 1], "over_white": "#ffffff"}})"); },
                     {"mixes"});
  expect_input_error([&] { resolve(R"({"paint": {"K": [1, 1, 1]}})"); }, {"K but not S"});
  expect_input_error([&] { resolve(R"({"paint": {"over_black": [0.1, 0.1, 0.1]}})"); },
                     {"over_black but not over_white"});
  expect_input_error([&] { resolve(R"({"paint": {}})"); }, {"needs K and S"});
  expect_input_error([&] { resolve(R"({"paint": {"K": [1, -0.5, 1], "S": [1, 1, 1]}})"); },
                     {"non-negative", "channel G"});
  expect_input_error([&] { resolve(R"({"paint": {"over_white": "#000000", "over_black": "#000000"}})"); },
                     {"channel R"});
  expect_input_error([&] { resolve(R"({"paint": 3})"); }, {"a paint is a name"});
}

TEST(PaintLibrary, UnknownKeyInsidePaintIsReported) {
  const PaintLibrary library;
  const Parameters layer = parse(R"({"paint": {"K": [1, 1, 1], "S": [1, 1, 1], "over_whte": "#ffffff"}})");
  const Error error = expect_input_error([&] { library.resolve(layer, "paint"); }, {"over_whte"});
  EXPECT_NE(error.message().find("over_white"), std::string::npos) << error.message();
}

TEST(PaintLibrary, ScenePaintsAliasAndShadow) {
  PaintLibrary library;
  const Parameters scene = parse(R"({"paints": {
      "warm": "indian_red",
      "indian_red": {"K": [0.5, 0.5, 0.5], "S": [0.1, 0.1, 0.1]},
      "mist": {"over_white": [0.9, 0.9, 0.95], "over_black": [0.3, 0.3, 0.35]}
    },
    "layer": {"paint": "indian_red", "other": "warm", "third": "mist"}})");
  library.add_scene_paints(scene.child("paints"));
  const Parameters layer = scene.child("layer");

  // "warm" was defined before the shadowing entry, so it is Curtis' Indian Red.
  const Paint warm = library.resolve(layer, "other");
  EXPECT_EQ(warm.name, "warm");
  EXPECT_FLOAT_EQ(warm.K[2], 1.50f);
  const Paint shadowing = library.resolve(layer, "paint");
  EXPECT_EQ(shadowing.name, "indian_red");
  EXPECT_FLOAT_EQ(shadowing.K[2], 0.5f);
  EXPECT_EQ(library.resolve(layer, "third").name, "mist");

  const std::vector<std::string> names = library.names();
  EXPECT_EQ(names.size(), 14u);  // 12 built-ins (one shadowed, listed once) + warm + mist
  EXPECT_EQ(std::count(names.begin(), names.end(), "indian_red"), 1);
  EXPECT_NE(std::find(names.begin(), names.end(), "mist"), names.end());
  // A fresh library still has Curtis' paint.
  EXPECT_FLOAT_EQ(PaintLibrary().resolve(layer, "paint").K[2], 1.50f);
}

TEST(PaintLibrary, ScenePaintErrorsNameTheirEntry) {
  PaintLibrary library;
  const Parameters scene = parse(R"({"paints": {"ok": "burnt_umber", "bad": "burnt_umbre"}})");
  const Error error =
      expect_input_error([&] { library.add_scene_paints(scene.child("paints")); }, {"did you mean 'burnt_umber'"});
  EXPECT_EQ(error.where().path, "paints.bad");
}

TEST(PaintLibrary, ResolvesFreeStandingJson) {
  const PaintLibrary library;
  const SourceLocation where{"--set paint=...", 0, 0, "styles.wc.paint"};
  EXPECT_EQ(library.resolve(Json("hookers_green"), where, "hint").name, "hookers_green");
  const Paint paint = library.resolve(Json::parse(R"({"K": [1, 2, 3], "S": [0.5, 0.5, 0.5]})"), where, "hint");
  EXPECT_EQ(paint.name, "hint");
  EXPECT_FLOAT_EQ(paint.K[2], 3.0f);
  const Error error = expect_input_error(
      [&] { library.resolve(Json::parse(R"({"K": [1, 2, -3], "S": [0.5, 0.5, 0.5]})"), where, "hint"); },
      {"channel B"});
  EXPECT_EQ(error.where().file, "--set paint=...");
  EXPECT_EQ(error.where().path, "styles.wc.paint.K");
  expect_input_error([&] { library.resolve(Json("nope"), where, "hint"); }, {"unknown paint 'nope'"});
}

// ---- swatch chart ----

TEST(SwatchChart, LayoutAndColoursAsDocumented) {
  const std::vector<Paint> paints = {*find_builtin_paint("quinacridone_rose"), *find_builtin_paint("cerulean_blue"),
                                     *find_builtin_paint("hansa_yellow")};
  const int s = 16, g = 2, p = s + g, n = 3;  // g = max(1, s/8)
  const ImageBuffer chart = render_swatch_chart(paints, s);
  EXPECT_EQ(chart.width(), 10 * p + 3 * g);
  EXPECT_EQ(chart.height(), 2 * g + 2 * n * p);
  ASSERT_EQ(chart.channel_names(), (std::vector<std::string>{"R", "G", "B", "A"}));

  const auto expect_pixel = [&](int x, int y, const Rgb& expected, const std::string& what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(chart.at(x, y, c), expected[c], 1e-6) << what << " channel " << c;
    EXPECT_EQ(chart.at(x, y, 3), 1.0f) << what;
  };
  const float thicknesses[5] = {0.25f, 0.5f, 1.0f, 2.0f, 4.0f};
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 5; ++k) {
      const KmLayer layer = km_layer(paints[i].K, paints[i].S, thicknesses[k]);
      const int y = g + i * p + s / 2;
      expect_pixel(g + k * p + s / 2, y, km_over_paper(layer, Rgb::Ones()), paints[i].name + " over white");
      expect_pixel(2 * g + 5 * p + k * p + s / 2, y, layer.R, paints[i].name + " over black");
    }
    for (int j = 0; j < n; ++j) {
      // Composited from the paper upward (DESIGN.md §3): paint j on white, paint i over it.
      const Rgb on_paper = km_over_paper(km_layer(paints[j].K, paints[j].S, 1.0f), Rgb::Ones());
      expect_pixel(g + j * p + s / 2, 2 * g + n * p + i * p + s / 2,
                   km_over_paper(km_layer(paints[i].K, paints[i].S, 1.0f), on_paper),
                   paints[i].name + " over " + paints[j].name);
    }
  }
  // The rose ramp at thickness 1 over white is the published test vector.
  expect_pixel(g + 2 * p + s / 2, g + s / 2, Rgb(0.646119f, 0.053565f, 0.324216f), "test vector");
  // Bare paper between swatches, the black stripe between black swatches.
  expect_pixel(0, 0, Rgb::Ones(), "margin");
  expect_pixel(g + s, g + s / 2, Rgb::Ones(), "gap between white swatches");
  expect_pixel(2 * g + 5 * p + s, g + s / 2, Rgb::Zero(), "stripe between black swatches");
  expect_pixel(g + 5 * p, 0, Rgb::Zero(), "stripe edge");
  expect_pixel(chart.width() - 1, g + s / 2, Rgb::Ones(), "right margin");
  expect_pixel(g + n * p, 2 * g + n * p + s / 2, Rgb::Ones(), "right of the glaze grid");
}

TEST(SwatchChart, WideGlazeGridWidensTheChart) {
  const int s = 4, g = 1, p = s + g;
  const ImageBuffer chart = render_swatch_chart(builtin_paints(), s);
  EXPECT_EQ(chart.width(), std::max(10 * p + 3 * g, g + 12 * p));
  EXPECT_EQ(chart.height(), 2 * g + 2 * 12 * p);
  expect_input_error([] { render_swatch_chart(builtin_paints(), 0); }, {"swatch"});
}

}  // namespace
}  // namespace limner
