#include "core/json_document.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace limner {
namespace {

// Runs `action`, which must throw a limner::Error, and returns that error.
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

// Columns below are counted by hand from this text.
const char* const kScene =
    "{\n"
    "  \"render\": {\n"
    "    \"width\": 640,\n"
    "    \"spp\": 4\n"
    "  },\n"
    "  \"objects\": [\n"
    "    {\"mesh\": \"builtin:teapot\"},\n"
    "    {\"mesh\": \"builtin:sphere\", \"transform\": {\"rotate\": [0, 45, 0]}}\n"
    "  ]\n"
    "}\n";

std::shared_ptr<JsonDocument> scene() { return JsonDocument::parse_text(kScene, "scene.json", "/scenes"); }

TEST(JsonDocument, ParsesValuesAndKeepsLabelAndDirectory) {
  const auto document = scene();
  EXPECT_EQ(document->root()["render"]["width"], 640);
  EXPECT_EQ(document->root()["objects"][1]["mesh"], "builtin:sphere");
  EXPECT_EQ(document->file_label(), "scene.json");
  EXPECT_EQ(document->directory(), std::filesystem::path("/scenes"));
}

TEST(JsonDocument, LocatesMembersAtTheirKeys) {
  const auto document = scene();
  const SourceLocation render = document->locate(JsonPointer("/render"));
  EXPECT_EQ(render.file, "scene.json");
  EXPECT_EQ(render.line, 2);
  EXPECT_EQ(render.column, 3);
  const SourceLocation width = document->locate(JsonPointer("/render/width"));
  EXPECT_EQ(width.line, 3);
  EXPECT_EQ(width.column, 5);
  EXPECT_EQ(width.path, "render.width");
  const SourceLocation spp = document->locate(JsonPointer("/render/spp"));
  EXPECT_EQ(spp.line, 4);
  EXPECT_EQ(spp.column, 5);
  // Several members on one line: "transform" starts at column 32 of line 8.
  const SourceLocation transform = document->locate(JsonPointer("/objects/1/transform"));
  EXPECT_EQ(transform.line, 8);
  EXPECT_EQ(transform.column, 32);
  EXPECT_EQ(document->locate(JsonPointer("/objects/1/transform/rotate")).column, 46);
}

TEST(JsonDocument, LocatesArrayElementsAtTheirFirstCharacter) {
  const auto document = scene();
  const SourceLocation first = document->locate(JsonPointer("/objects/0"));
  EXPECT_EQ(first.line, 7);
  EXPECT_EQ(first.column, 5);
  EXPECT_EQ(first.path, "objects[0]");
  const SourceLocation angle = document->locate(JsonPointer("/objects/1/transform/rotate/1"));
  EXPECT_EQ(angle.line, 8);
  EXPECT_EQ(angle.column, 60);
  EXPECT_EQ(angle.path, "objects[1].transform.rotate[1]");
  const SourceLocation root = document->locate(JsonPointer(""));
  EXPECT_EQ(root.line, 1);
  EXPECT_EQ(root.column, 1);
  EXPECT_EQ(root.path, "");
}

TEST(JsonDocument, CountsColumnsInCharactersNotBytes) {
  // "é" is two bytes in UTF-8 but one column.
  const auto document = JsonDocument::parse_text("{\"\xC3\xA9\": 1, \"b\": 2}", "utf8.json");
  EXPECT_EQ(document->locate(JsonPointer("/b")).column, 10);
}

TEST(JsonDocument, AbsentValuesFallBackToTheNearestAncestor) {
  const auto document = scene();
  const SourceLocation height = document->locate(JsonPointer("/render/height"));
  EXPECT_EQ(height.line, 2);
  EXPECT_EQ(height.column, 3);
  EXPECT_EQ(height.path, "render.height");
}

TEST(JsonDocument, DocumentsBuiltInCodeHaveNoPositions) {
  const auto document = JsonDocument::from_json(Json{{"render", {{"width", 8}}}}, "builtin:demo");
  const SourceLocation width = document->locate(JsonPointer("/render/width"));
  EXPECT_EQ(width.file, "builtin:demo");
  EXPECT_EQ(width.line, 0);
  EXPECT_EQ(width.column, 0);
  EXPECT_EQ(width.path, "render.width");
}

TEST(JsonDocument, MalformedJsonIsReportedAtItsLineAndColumn) {
  const Error trailing_comma = error_from([] { JsonDocument::parse_text("{\n  \"a\": 1,\n}", "bad.json"); });
  EXPECT_EQ(trailing_comma.kind(), ErrorKind::BadInput);
  EXPECT_EQ(trailing_comma.where().file, "bad.json");
  EXPECT_EQ(trailing_comma.where().line, 3);
  EXPECT_EQ(trailing_comma.where().column, 1);
  EXPECT_TRUE(contains(trailing_comma.message(), "malformed JSON: unexpected '}'")) << trailing_comma.message();
  EXPECT_FALSE(contains(trailing_comma.message(), "json.exception")) << trailing_comma.message();

  // A misspelt literal is reported where it starts.
  const Error literal = error_from([] { JsonDocument::parse_text("{\n  \"a\": tru\n}", "bad.json"); });
  EXPECT_EQ(literal.where().line, 2);
  EXPECT_EQ(literal.where().column, 8);
  EXPECT_TRUE(contains(literal.message(), "invalid literal")) << literal.message();

  const Error unterminated = error_from([] { JsonDocument::parse_text("[1, 2", "bad.json"); });
  EXPECT_EQ(unterminated.where().line, 1);
  EXPECT_EQ(unterminated.where().column, 6);
  EXPECT_TRUE(contains(unterminated.message(), "end of input")) << unterminated.message();
}

TEST(JsonDocument, EmptyDocumentIsAnError) {
  const Error error = error_from([] { JsonDocument::parse_text("  \n", "empty.json"); });
  EXPECT_EQ(error.kind(), ErrorKind::BadInput);
  EXPECT_TRUE(contains(error.message(), "empty")) << error.message();
}

TEST(JsonDocument, NumberBeyondDoubleRangeIsReportedAtTheNumber) {
  const Error error = error_from([] { JsonDocument::parse_text("{\"a\": [1, 1e999]}", "big.json"); });
  EXPECT_EQ(error.kind(), ErrorKind::BadInput);
  EXPECT_EQ(error.where().line, 1);
  EXPECT_EQ(error.where().column, 11);
  EXPECT_EQ(error.where().path, "a[1]");
  EXPECT_TRUE(contains(error.message(), "1e999")) << error.message();
}

TEST(JsonDocument, DuplicateKeyIsReportedAtTheSecondOccurrence) {
  const Error error = error_from([] { JsonDocument::parse_text("{\n \"a\": 1,\n \"a\": 2\n}", "dup.json"); });
  EXPECT_EQ(error.kind(), ErrorKind::BadInput);
  EXPECT_EQ(error.where().line, 3);
  EXPECT_EQ(error.where().column, 2);
  EXPECT_TRUE(contains(error.message(), "duplicate key 'a'")) << error.message();
  EXPECT_TRUE(contains(error.message(), "line 2")) << error.message();
}

TEST(JsonDocument, DuplicateKeysAreComparedAfterDecodingEscapes) {
  EXPECT_THROW(JsonDocument::parse_text("{\"a\\/b\": 1, \"a/b\": 2}", "dup.json"), Error);
  // The same key in two different objects is fine.
  EXPECT_NO_THROW(JsonDocument::parse_text("{\"x\": {\"a\": 1}, \"y\": {\"a\": 2}}", "ok.json"));
}

TEST(JsonDocument, KeysNeedingPointerEscapesAreLocated) {
  const auto document = JsonDocument::parse_text("{\"x\": 0, \"a/b~c\": 1}", "escape.json");
  EXPECT_EQ(document->locate(JsonPointer("/a~1b~0c")).column, 10);
}

TEST(JsonDocument, MissingFileIsAnErrorNamingIt) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "limner-no-such-scene.json";
  const Error error = error_from([&] { JsonDocument::parse_file(file); });
  EXPECT_EQ(error.kind(), ErrorKind::BadInput);
  EXPECT_EQ(error.where().file, file.string());
  EXPECT_TRUE(contains(error.formatted(), file.string())) << error.formatted();
}

TEST(JsonDocument, ParsesFilesRelativeToTheirFolder) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "limner-json-document-test";
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / "scene.json";
  std::ofstream(file) << "{\n  \"a\": [1,\n    oops]\n}";
  const Error error = error_from([&] { JsonDocument::parse_file(file); });
  EXPECT_EQ(error.where().file, file.string());
  EXPECT_EQ(error.where().line, 3);
  EXPECT_EQ(error.where().column, 5);
  std::ofstream(file) << "{\"a\": 1}";
  const auto document = JsonDocument::parse_file(file);
  EXPECT_EQ(document->root()["a"], 1);
  EXPECT_EQ(document->directory(), folder);
  std::filesystem::remove_all(folder);
}

TEST(JsonDocument, PrintedTextIsLocatedByPathOnly) {
  const auto document = scene();
  document->omit_lines_from_locations();
  const SourceLocation width = document->locate(JsonPointer("/render/width"));
  EXPECT_EQ(width.line, 0);
  EXPECT_EQ(width.column, 0);
  EXPECT_EQ(width.path, "render.width");
  const JsonDocument copy(*document);  // the loader reads copies
  EXPECT_EQ(copy.locate(JsonPointer("/render/width")).line, 0);
  EXPECT_EQ(copy.keys_in_file_order(JsonPointer("")), document->keys_in_file_order(JsonPointer("")));
}

TEST(JsonDocument, SplitsDottedPaths) {
  EXPECT_EQ(split_dotted_path("objects.0.transform.rotate"),
            (std::vector<std::string>{"objects", "0", "transform", "rotate"}));
  EXPECT_EQ(split_dotted_path("render"), (std::vector<std::string>{"render"}));
  EXPECT_EQ(split_dotted_path("a..b"), (std::vector<std::string>{"a", "", "b"}));
}

TEST(JsonDocument, DisplayPathUsesDotsAndBrackets) {
  EXPECT_EQ(JsonDocument::display_path(JsonPointer("/styles/wc/layers/1/paint")), "styles.wc.layers[1].paint");
  EXPECT_EQ(JsonDocument::display_path(JsonPointer("/objects/0")), "objects[0]");
  EXPECT_EQ(JsonDocument::display_path(JsonPointer("/a/0/1")), "a[0][1]");
  EXPECT_EQ(JsonDocument::display_path(JsonPointer("")), "");
}

TEST(JsonDocument, KeysInFileOrder) {
  const auto document = JsonDocument::parse_text("{\"zeta\": 1, \"alpha\": 2, \"mid\": 3}", "order.json");
  EXPECT_EQ(document->keys_in_file_order(JsonPointer("")), (std::vector<std::string>{"zeta", "alpha", "mid"}));
  EXPECT_TRUE(document->keys_in_file_order(JsonPointer("/zeta")).empty());
  EXPECT_TRUE(document->keys_in_file_order(JsonPointer("/absent")).empty());
}

TEST(ApplyOverride, SetsANestedValueAndNamesTheArgument) {
  const auto document = scene();
  apply_override(*document, "render.width=1280");
  EXPECT_EQ(document->root()["render"]["width"], 1280);
  const SourceLocation width = document->locate(JsonPointer("/render/width"));
  EXPECT_EQ(width.file, "--set render.width=1280");
  EXPECT_EQ(width.line, 0);
  EXPECT_EQ(width.column, 0);
  EXPECT_EQ(width.path, "render.width");
  // Its neighbours still come from the file.
  EXPECT_EQ(document->locate(JsonPointer("/render/spp")).file, "scene.json");
}

TEST(ApplyOverride, IndexesArraysWithNumbers) {
  const auto document = scene();
  apply_override(*document, "objects.1.transform.rotate=[0,90,0]");
  EXPECT_EQ(document->root()["objects"][1]["transform"]["rotate"], Json::parse("[0,90,0]"));
  apply_override(*document, "objects.1.transform.rotate.2=30");
  EXPECT_EQ(document->root()["objects"][1]["transform"]["rotate"], Json::parse("[0,90,30]"));
}

TEST(ApplyOverride, ValueThatIsNotJsonIsABareString) {
  const auto document = scene();
  apply_override(*document, "objects.0.mesh=builtin:cube");
  EXPECT_EQ(document->root()["objects"][0]["mesh"], "builtin:cube");
  apply_override(*document, "objects.0.mesh=\"quoted\"");
  EXPECT_EQ(document->root()["objects"][0]["mesh"], "quoted");
  apply_override(*document, "render.spp=true");
  EXPECT_EQ(document->root()["render"]["spp"], true);
}

TEST(ApplyOverride, NumericKeyOfAnObjectIsAKey) {
  const auto document = JsonDocument::parse_text("{\"frames\": {\"1\": \"a\"}}", "keys.json");
  apply_override(*document, "frames.1=b");
  EXPECT_EQ(document->root()["frames"]["1"], "b");
}

TEST(ApplyOverride, NewFinalKeyIsAddedAfterTheFileOnes) {
  const auto document = scene();
  apply_override(*document, "render.seed=7");
  EXPECT_EQ(document->root()["render"]["seed"], 7);
  EXPECT_EQ(document->keys_in_file_order(JsonPointer("/render")),
            (std::vector<std::string>{"width", "spp", "seed"}));
}

TEST(ApplyOverride, ReplacingAnObjectMovesItsChildrenToTheArgument) {
  const auto document = scene();
  apply_override(*document, "render={\"width\": \"abc\"}");
  const SourceLocation width = document->locate(JsonPointer("/render/width"));
  EXPECT_EQ(width.file, "--set render={\"width\": \"abc\"}");
  // The replaced member keeps its place among its siblings.
  EXPECT_EQ(document->keys_in_file_order(JsonPointer("")), (std::vector<std::string>{"render", "objects"}));
}

TEST(ApplyOverride, UnknownIntermediateKeySuggestsTheClosest) {
  const auto document = scene();
  const Error error = error_from([&] { apply_override(*document, "render.widht.x=1"); });
  EXPECT_EQ(error.kind(), ErrorKind::BadInput);
  EXPECT_EQ(error.where().file, "--set render.widht.x=1");
  EXPECT_TRUE(contains(error.message(), "unknown path 'render.widht'")) << error.message();
  EXPECT_TRUE(contains(error.message(), "did you mean 'render.width'?")) << error.message();
}

TEST(ApplyOverride, IndexPastTheEndIsAnError) {
  const auto document = scene();
  const Error error = error_from([&] { apply_override(*document, "objects.2.mesh=builtin:cube"); });
  EXPECT_EQ(error.where().file, "--set objects.2.mesh=builtin:cube");
  EXPECT_TRUE(contains(error.message(), "out of range")) << error.message();
  EXPECT_THROW(apply_override(*document, "objects.first.mesh=x"), Error);
}

TEST(ApplyOverride, PathThroughAValueIsAnError) {
  const auto document = scene();
  const Error error = error_from([&] { apply_override(*document, "render.width.x=1"); });
  EXPECT_EQ(error.where().file, "--set render.width.x=1");
  EXPECT_TRUE(contains(error.message(), "'render.width'")) << error.message();
  EXPECT_EQ(document->root()["render"]["width"], 640);
}

TEST(ApplyOverride, MalformedAssignmentsAreErrors) {
  const auto document = scene();
  const Error no_equals = error_from([&] { apply_override(*document, "render.width"); });
  EXPECT_EQ(no_equals.where().file, "--set render.width");
  EXPECT_THROW(apply_override(*document, "=5"), Error);
  EXPECT_THROW(apply_override(*document, "render..width=5"), Error);
}

TEST(EditDistance, KnownValues) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("sitting", "kitten"), 3);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("abc", ""), 3);
  EXPECT_EQ(edit_distance("same", "same"), 0);
  EXPECT_EQ(edit_distance("width", "widht"), 2);  // a swap is two edits in Levenshtein's measure
}

TEST(ClosestMatch, SuggestsOnlyLikelyTypos) {
  const std::vector<std::string> keys = {"width", "height", "spp", "shininess"};
  EXPECT_EQ(closest_match("widht", keys), "width");
  EXPECT_EQ(closest_match("shininesss", keys), "shininess");
  EXPECT_EQ(closest_match("sp", keys), "spp");
  EXPECT_EQ(closest_match("colour", keys), "");
  EXPECT_EQ(closest_match("x", {"y"}), "");
  EXPECT_EQ(closest_match("anything", {}), "");
}

}  // namespace
}  // namespace limner
