#include "core/parameters.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

template <typename Action>
Error error_from(Action action) {
  try {
    action();
  } catch (const Error& error) {
    return error;
  }
  ADD_FAILURE() << "expected a limner::Error";
  return Error(ErrorKind::RenderFailure, {}, "no error was thrown");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// One key per line, so a key's line is its position in this list (+1 for the brace)
// and every key starts at column 3.
const char* const kValues =
    "{\n"
    "  \"count\": 640,\n"           // 2
    "  \"word\": \"abc\",\n"        // 3
    "  \"half\": 2.5,\n"            // 4
    "  \"whole\": 2.0,\n"           // 5
    "  \"zero\": 0,\n"              // 6
    "  \"huge\": 1e300,\n"          // 7
    "  \"giant\": 18446744073709551615,\n"  // 8
    "  \"flag\": true,\n"           // 9
    "  \"position\": [1, 2, 3],\n"  // 10
    "  \"pair\": [0.5, -1],\n"      // 11
    "  \"short\": [1, 2],\n"        // 12
    "  \"mixed\": [1, \"a\", 3],\n" // 13
    "  \"red\": \"#ff0000\",\n"     // 14
    "  \"gray\": \"#808080\",\n"    // 15
    "  \"linear\": [0.5, 0.25, 1],\n"  // 16
    "  \"negative\": [-1, 0, 0],\n" // 17
    "  \"look\": \"phnog\",\n"      // 18
    "  \"nested\": {\"a\": 1},\n"   // 19
    "  \"layers\": [{\"a\": 1}, 7],\n"  // 20
    "  \"list\": [{\"a\": 1}, {\"b\": 2}],\n"  // 21
    "  \"tiny\": 1e-3\n"            // 22
    "}\n";

Parameters values() {
  return Parameters(JsonDocument::parse_text(kValues, "values.json"), JsonPointer(""));
}

void expect_at(const Error& error, int line, int column) {
  EXPECT_EQ(error.kind(), ErrorKind::BadInput);
  EXPECT_EQ(error.where().file, "values.json");
  EXPECT_EQ(error.where().line, line) << error.formatted();
  EXPECT_EQ(error.where().column, column) << error.formatted();
}

TEST(Parameters, GetIntReadsIntegersAndFallsBack) {
  const Parameters params = values();
  EXPECT_EQ(params.get_int("count", 1), 640);
  EXPECT_EQ(params.get_int("whole", 1), 2);  // 2.0 is integral
  EXPECT_EQ(params.get_int("absent", 17), 17);
}

TEST(Parameters, GetIntRejectsNonIntegers) {
  const Parameters params = values();
  const Error word = error_from([&] { params.get_int("word", 1); });
  expect_at(word, 3, 3);
  EXPECT_EQ(word.message(), "word must be an integer, got \"abc\"");
  EXPECT_EQ(word.where().path, "word");
  const Error half = error_from([&] { params.get_int("half", 1); });
  expect_at(half, 4, 3);
  EXPECT_EQ(half.message(), "half must be an integer, got 2.5");
  EXPECT_THROW(params.get_int("flag", 1), Error);
}

TEST(Parameters, GetIntChecksRange) {
  const Parameters params = values();
  const Error below = error_from([&] { params.get_int("zero", 1, 1); });
  expect_at(below, 6, 3);
  EXPECT_EQ(below.message(), "zero must be at least 1, got 0");
  const Error between = error_from([&] { params.get_int("count", 1, 1, 64); });
  EXPECT_EQ(between.message(), "count must be between 1 and 64, got 640");
  const Error above = error_from([&] { params.get_int("count", 1, std::numeric_limits<int>::min(), 100); });
  EXPECT_EQ(above.message(), "count must be at most 100, got 640");
  // Beyond int itself.
  EXPECT_THROW(params.get_int("huge", 1), Error);
  EXPECT_THROW(params.get_int("giant", 1), Error);
}

TEST(Parameters, GetNumberAndFloat) {
  const Parameters params = values();
  EXPECT_DOUBLE_EQ(params.get_number("half", 0.0), 2.5);
  EXPECT_DOUBLE_EQ(params.get_number("huge", 0.0), 1e300);
  EXPECT_DOUBLE_EQ(params.get_number("absent", 0.75), 0.75);
  EXPECT_FLOAT_EQ(params.get_float("tiny", 0.0f), 0.001f);
  const Error word = error_from([&] { params.get_number("word", 0.0); });
  EXPECT_EQ(word.message(), "word must be a number, got \"abc\"");
  const Error range = error_from([&] { params.get_number("half", 0.0, 0.0, 1.0); });
  EXPECT_EQ(range.message(), "half must be between 0 and 1, got 2.5");
  const Error at_most = error_from([&] { params.get_float("half", 0.0f, -std::numeric_limits<float>::infinity(), 2.0f); });
  EXPECT_EQ(at_most.message(), "half must be at most 2, got 2.5");
  // A float limit reads as written, not as its double expansion (0.009999999776482582).
  const Error float_limits = error_from([&] { params.get_float("half", 0.0f, 0.01f, 0.1f); });
  EXPECT_EQ(float_limits.message(), "half must be between 0.01 and 0.1, got 2.5");
  // 1e300 is a double but no float.
  const Error huge = error_from([&] { params.get_float("huge", 0.0f); });
  expect_at(huge, 7, 3);
  EXPECT_TRUE(contains(huge.message(), "out of range")) << huge.message();
}

TEST(Parameters, GetBoolAndString) {
  const Parameters params = values();
  EXPECT_TRUE(params.get_bool("flag", false));
  EXPECT_FALSE(params.get_bool("absent", false));
  EXPECT_EQ(error_from([&] { params.get_bool("word", false); }).message(),
            "word must be true or false, got \"abc\"");
  EXPECT_EQ(params.get_string("word", ""), "abc");
  EXPECT_EQ(params.get_string("absent", "fallback"), "fallback");
  const Error count = error_from([&] { params.get_string("count", ""); });
  expect_at(count, 2, 3);
  EXPECT_EQ(count.message(), "count must be a string, got 640");
  EXPECT_EQ(params.require_string("word"), "abc");
  const Error missing = error_from([&] { params.require_string("name"); });
  EXPECT_TRUE(contains(missing.message(), "missing key 'name'")) << missing.message();
}

TEST(Parameters, GetChoiceListsChoicesAndSuggests) {
  const Parameters params = values();
  const std::vector<std::string> looks = {"phong", "watercolor", "painterly"};
  EXPECT_EQ(params.get_choice("absent", "phong", looks), "phong");
  EXPECT_EQ(params.get_choice("word", "", {"abc", "def"}), "abc");
  const Error error = error_from([&] { params.get_choice("look", "phong", looks); });
  expect_at(error, 18, 3);
  EXPECT_TRUE(contains(error.message(), "'phong', 'watercolor', 'painterly'")) << error.message();
  EXPECT_TRUE(contains(error.message(), "did you mean 'phong'?")) << error.message();
  EXPECT_THROW(params.get_choice("count", "phong", looks), Error);
}

TEST(Parameters, GetVectors) {
  const Parameters params = values();
  EXPECT_EQ(params.get_vec3("position", Vec3f::Zero()), Vec3f(1, 2, 3));
  EXPECT_EQ(params.get_vec3("absent", Vec3f(4, 5, 6)), Vec3f(4, 5, 6));
  EXPECT_EQ(params.get_vec2("pair", Vec2f::Zero()), Vec2f(0.5f, -1.0f));
  const Error short_vector = error_from([&] { params.get_vec3("short", Vec3f::Zero()); });
  expect_at(short_vector, 12, 3);
  EXPECT_EQ(short_vector.message(), "short must be an array of 3 numbers, got an array of 2 elements");
  EXPECT_THROW(params.get_vec2("position", Vec2f::Zero()), Error);
  EXPECT_THROW(params.get_vec3("word", Vec3f::Zero()), Error);
  // A bad element is reported at the element: "a" on line 13, column 16.
  const Error mixed = error_from([&] { params.get_vec3("mixed", Vec3f::Zero()); });
  expect_at(mixed, 13, 16);
  EXPECT_EQ(mixed.message(), "mixed[1] must be a number, got \"a\"");
  EXPECT_EQ(mixed.where().path, "mixed[1]");
}

TEST(Parameters, GetColorConvertsSrgbHexToLinear) {
  const Parameters params = values();
  const Rgb red = params.get_color("red", Rgb::Zero());
  EXPECT_FLOAT_EQ(red[0], 1.0f);
  EXPECT_FLOAT_EQ(red[1], 0.0f);
  EXPECT_FLOAT_EQ(red[2], 0.0f);
  // sRGB 128/255 decodes to ((128/255 + 0.055) / 1.055)^2.4 = 0.2158605 (IEC 61966-2-1).
  const Rgb gray = params.get_color("gray", Rgb::Zero());
  for (int channel = 0; channel < 3; ++channel) EXPECT_NEAR(gray[channel], 0.2158605f, 1e-6f);
}

TEST(Parameters, GetColorTakesArraysAsLinear) {
  const Parameters params = values();
  const Rgb linear = params.get_color("linear", Rgb::Zero());
  EXPECT_FLOAT_EQ(linear[0], 0.5f);
  EXPECT_FLOAT_EQ(linear[1], 0.25f);
  EXPECT_FLOAT_EQ(linear[2], 1.0f);
  const Rgb fallback = params.get_color("absent", Rgb(0.1f, 0.2f, 0.3f));
  EXPECT_FLOAT_EQ(fallback[2], 0.3f);
}

TEST(Parameters, GetColorErrorsNameBothForms) {
  const Parameters params = values();
  for (const char* key : {"word", "count", "short"}) {
    const Error error = error_from([&] { params.get_color(key, Rgb::Zero()); });
    EXPECT_TRUE(contains(error.message(), "\"#rrggbb\"")) << error.message();
    EXPECT_TRUE(contains(error.message(), "[r, g, b]")) << error.message();
  }
  const Error negative = error_from([&] { params.get_color("negative", Rgb::Zero()); });
  EXPECT_EQ(negative.where().path, "negative[0]");
}

TEST(Parameters, GetJsonReturnsTheRawValueAndMarksItRead) {
  const Parameters params = values();
  EXPECT_EQ(params.get_json("position"), Json::parse("[1, 2, 3]"));
  EXPECT_THROW(params.get_json("absent"), Error);
}

TEST(Parameters, Children) {
  const Parameters params = values();
  const Parameters nested = params.child("nested");
  EXPECT_EQ(nested.get_int("a", 0), 1);
  EXPECT_EQ(nested.location().line, 19);
  EXPECT_EQ(nested.location().path, "nested");
  const Error missing = error_from([&] { params.child("absent"); });
  EXPECT_TRUE(contains(missing.message(), "missing key 'absent'")) << missing.message();
  const Error not_object = error_from([&] { params.child("count"); });
  EXPECT_EQ(not_object.message(), "count must be an object, got 640");
  EXPECT_FALSE(params.optional_child("absent").has_value());
  ASSERT_TRUE(params.optional_child("nested").has_value());
  EXPECT_EQ(params.optional_child("nested")->pointer(), JsonPointer("/nested"));
}

TEST(Parameters, ChildArrays) {
  const Parameters params = values();
  const std::vector<Parameters> list = params.child_array("list");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].get_int("b", 0), 2);
  EXPECT_EQ(list[1].location().path, "list[1]");
  EXPECT_TRUE(params.child_array("absent").empty());
  // 7, the second element of "layers", is on line 20 at column 24.
  const Error element = error_from([&] { params.child_array("layers"); });
  expect_at(element, 20, 24);
  EXPECT_EQ(element.message(), "layers[1] must be an object, got 7");
  EXPECT_THROW(params.child_array("count"), Error);
}

TEST(Parameters, ConstructorRequiresAnObject) {
  const auto document = JsonDocument::parse_text("{\"a\": [1], \"b\": {}}", "values.json");
  EXPECT_NO_THROW(Parameters(document, JsonPointer("/b")));
  EXPECT_THROW(Parameters(document, JsonPointer("/a")), Error);
  EXPECT_THROW(Parameters(document, JsonPointer("/c")), Error);
}

TEST(Parameters, KeysComeInFileOrder) {
  const auto document = JsonDocument::parse_text("{\"zeta\": 1, \"alpha\": 2, \"mid\": 3}", "order.json");
  const Parameters params(document, JsonPointer(""));
  EXPECT_EQ(params.keys(), (std::vector<std::string>{"zeta", "alpha", "mid"}));
  EXPECT_NO_THROW(params.finish());  // walking the keys handles them all
}

TEST(Parameters, FinishReportsUnreadKeysWithASuggestion) {
  const auto document = JsonDocument::parse_text(
      "{\"styles\": {\"wc\": {\"layers\": [\n"
      "  {\"paint\": \"indian_red\",\n"
      "   \"shininesss\": 40}\n"
      "]}}}",
      "style.json");
  const Parameters layer(document, JsonPointer("/styles/wc/layers/0"));
  layer.get_string("paint", "");
  layer.get_number("shininess", 10.0);
  const Error error = error_from([&] { layer.finish(); });
  EXPECT_EQ(error.where().file, "style.json");
  EXPECT_EQ(error.where().line, 3);
  EXPECT_EQ(error.where().column, 4);
  EXPECT_EQ(error.where().path, "styles.wc.layers[0].shininesss");
  EXPECT_TRUE(contains(error.message(), "unknown key 'shininesss'")) << error.message();
  EXPECT_TRUE(contains(error.message(), "did you mean 'shininess'?")) << error.message();
}

TEST(Parameters, FinishListsKnownKeysWhenNothingIsClose) {
  const auto document = JsonDocument::parse_text("{\"alpha\": 1, \"zzzzzzz\": 2}", "keys.json");
  const Parameters params(document, JsonPointer(""));
  params.get_int("alpha", 0);
  params.get_int("beta", 0);  // absent keys are known too
  const Error error = error_from([&] { params.finish(); });
  EXPECT_TRUE(contains(error.message(), "unknown key 'zzzzzzz'")) << error.message();
  EXPECT_TRUE(contains(error.message(), "alpha, beta")) << error.message();
}

TEST(Parameters, FinishPassesWhenEveryKeyIsReadOrAccepted) {
  const auto document = JsonDocument::parse_text("{\"a\": 1, \"b\": 2}", "keys.json");
  const Parameters params(document, JsonPointer(""));
  EXPECT_TRUE(params.has("a"));
  EXPECT_FALSE(params.has("c"));
  EXPECT_THROW(params.finish(), Error);  // has() alone does not read a key
  params.get_int("a", 0);
  params.accept("b");
  EXPECT_NO_THROW(params.finish());
}

TEST(Parameters, ErrorsAboutOverriddenValuesNameTheArgument) {
  const auto document = JsonDocument::parse_text("{\"render\": {\"width\": 640}}", "scene.json");
  apply_override(*document, "render.width=abc");
  const Parameters render(document, JsonPointer("/render"));
  const Error error = error_from([&] { render.get_int("width", 1); });
  EXPECT_EQ(error.where().file, "--set render.width=abc");
  EXPECT_EQ(error.where().line, 0);
  EXPECT_EQ(error.where().path, "render.width");
  EXPECT_EQ(error.message(), "width must be an integer, got \"abc\"");
  EXPECT_EQ(error.formatted(), "--set render.width=abc: error: width must be an integer, got \"abc\" (at render.width)");
}

TEST(Parameters, FailNamesTheKeyLocation) {
  const Parameters params = values();
  const Error error = error_from([&] { params.fail("flag", "flag cannot be used with word"); });
  expect_at(error, 9, 3);
  EXPECT_EQ(error.message(), "flag cannot be used with word");
}

TEST(Parameters, DefaultConstructedIsAnEmptyObject) {
  const Parameters params;
  EXPECT_FALSE(params.has("a"));
  EXPECT_EQ(params.get_int("a", 3), 3);
  EXPECT_TRUE(params.keys().empty());
  EXPECT_NO_THROW(params.finish());
}

// A document made by code (an animation track interpolating between ±1e308)
// can hold what no JSON file can: infinity and NaN. No getter lets them through.
TEST(Parameters, NonFiniteValuesMadeByCodeAreRefused) {
  for (const double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    Json object = Json::object();
    object["x"] = bad;
    object["v"] = Json::array({0.0, bad, 0.0});
    const Parameters params(JsonDocument::from_json(object, "made.json"), JsonPointer());
    EXPECT_TRUE(contains(error_from([&] { params.get_number("x", 0.0); }).message(), "x must be a finite number"));
    EXPECT_TRUE(contains(error_from([&] { params.get_float("x", 0.0f); }).message(), "x must be a finite number"));
    EXPECT_TRUE(contains(error_from([&] { params.get_int("x", 0); }).message(), "x must be an integer"));
    EXPECT_TRUE(contains(error_from([&] { params.get_vec3("v", Vec3f::Zero()); }).message(), "v[1]"));
  }
}

}  // namespace
}  // namespace limner
