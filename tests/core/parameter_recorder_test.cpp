// The recorder sees what a reader reads, with the reader's own fallback and
// limits, and nothing when no recording is active.
#include "core/parameter_recorder.h"
#include "core/parameters.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

std::shared_ptr<JsonDocument> document_of(const std::string& text) { return JsonDocument::parse_text(text, "test.json"); }

const RecordedParameter* find(const ParameterRecorder& recorder, const std::string& pointer) {
  for (const RecordedParameter& parameter : recorder.parameters())
    if (parameter.pointer.to_string() == pointer) return &parameter;
  return nullptr;
}

TEST(ParameterRecorder, InactiveOutsideAScope) {
  EXPECT_EQ(ParameterRecorder::active(), nullptr);
  ParameterRecorder recorder;
  const auto document = document_of(R"({"a": 1})");
  const Parameters p(document, JsonPointer());
  {
    ScopedParameterRecording recording(recorder);
    EXPECT_EQ(ParameterRecorder::active(), &recorder);
    p.get_number("a", 0.0);
  }
  EXPECT_EQ(ParameterRecorder::active(), nullptr);
  p.get_number("a", 0.0);
  p.get_int("b", 3);
  EXPECT_EQ(recorder.parameters().size(), 1u);
}

TEST(ParameterRecorder, RecordingsNest) {
  ParameterRecorder outer, inner;
  const auto document = document_of(R"({})");
  const Parameters p(document, JsonPointer());
  ScopedParameterRecording outer_recording(outer);
  {
    ScopedParameterRecording inner_recording(inner);
    p.get_bool("x", true);
  }
  p.get_bool("y", false);
  ASSERT_EQ(inner.parameters().size(), 1u);
  EXPECT_EQ(inner.parameters()[0].pointer.to_string(), "/x");
  ASSERT_EQ(outer.parameters().size(), 1u);
  EXPECT_EQ(outer.parameters()[0].pointer.to_string(), "/y");
}

TEST(ParameterRecorder, RecordsTypeFallbackLimitsChoicesAndPresence) {
  const auto document = document_of(R"({"block": {"count": 4, "mode": "b"}})");
  const Parameters root(document, JsonPointer());
  ParameterRecorder recorder;
  {
    ScopedParameterRecording recording(recorder);
    const Parameters block = root.child("block");
    block.get_int("count", 2, 1, 16);
    block.get_int("free", 7);
    block.get_float("amount", 0.08f, 1e-6f, 1.0f);
    block.get_choice("mode", "a", {"a", "b"});
    block.get_color("tint", Rgb(1.0f, 1.0f, 1.0f));
    block.get_vec3("where", Vec3f(1.0f, 2.0f, 0.5f));
    root.optional_child("extra");
    root.accept("known");
  }
  const RecordedParameter* count = find(recorder, "/block/count");
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(count->type, "integer");
  EXPECT_EQ(count->fallback, Json(2));
  EXPECT_EQ(count->min, 1.0);
  EXPECT_EQ(count->max, 16.0);
  EXPECT_TRUE(count->present);
  EXPECT_EQ(count->document, document.get());

  const RecordedParameter* free = find(recorder, "/block/free");
  ASSERT_NE(free, nullptr);
  EXPECT_FALSE(free->min.has_value());  // the int limits are no limits
  EXPECT_FALSE(free->max.has_value());
  EXPECT_FALSE(free->present);

  // A float fallback as written, not as the nearest double of the float.
  const RecordedParameter* amount = find(recorder, "/block/amount");
  ASSERT_NE(amount, nullptr);
  EXPECT_EQ(amount->type, "number");
  EXPECT_EQ(amount->fallback.get<double>(), 0.08);
  EXPECT_EQ(amount->min, 1e-6);
  EXPECT_EQ(amount->max, 1.0);

  const RecordedParameter* mode = find(recorder, "/block/mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->type, "choice");
  EXPECT_EQ(mode->choices, (std::vector<std::string>{"a", "b"}));

  const RecordedParameter* tint = find(recorder, "/block/tint");
  ASSERT_NE(tint, nullptr);
  EXPECT_EQ(tint->fallback, Json("#ffffff"));

  const RecordedParameter* where = find(recorder, "/block/where");
  ASSERT_NE(where, nullptr);
  EXPECT_EQ(where->fallback, Json::parse("[1, 2, 0.5]"));

  const RecordedParameter* extra = find(recorder, "/extra");
  ASSERT_NE(extra, nullptr);
  EXPECT_EQ(extra->type, "object");
  EXPECT_FALSE(extra->present);

  const RecordedParameter* known = find(recorder, "/known");
  ASSERT_NE(known, nullptr);
  EXPECT_EQ(known->type, "key");
}

TEST(ParameterRecorder, ParametersWithoutADocumentRecordNothing) {
  ParameterRecorder recorder;
  ScopedParameterRecording recording(recorder);
  const Parameters empty;
  EXPECT_EQ(empty.get_int("layers", 4, 0, 32), 4);
  EXPECT_TRUE(recorder.parameters().empty());
}

TEST(ParameterRecorder, JsonNumberIsTheShortestDecimalOfTheFloat) {
  EXPECT_EQ(json_number(0.08f).get<double>(), 0.08);
  EXPECT_EQ(json_number(0.65f).get<double>(), 0.65);
  EXPECT_EQ(float(json_number(1.0f / 3.0f).get<double>()), 1.0f / 3.0f);
  EXPECT_TRUE(json_number(std::numeric_limits<float>::infinity()).is_null());
}

}  // namespace
}  // namespace limner
