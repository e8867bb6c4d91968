// A preparation key's parameters come from the table (core/prepared_parameters.h):
// a change of a key declared prepared() changes the key, a change of any
// other (a colour) does not, and a default written out equals it left out.
#include "core/prepared_parameters.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

const ParameterTable& table() {
  using namespace parameter;
  static const ParameterTable t("test:", {"docs/none.md", "None", ""},
                                {integer("seeds", 8).range(1, 64).prepared(), color("paint", Rgb(1.0f, 0.0f, 0.0f)),
                                 object("texture").prepared(), real("opacity", 0.5f)});
  return t;
}

ContentKey key_of(const char* json) {
  ContentHasher hasher;
  add_prepared_parameters(hasher, table(), Json::parse(json));
  return hasher.key();
}

TEST(PreparedParameters, APreparedKeyChangesTheKeyAndAnyOtherDoesNot) {
  const ContentKey base = key_of(R"({"seeds": 8, "paint": [1, 0, 0], "texture": {"scale": 0.1}})");
  EXPECT_NE(key_of(R"({"seeds": 9, "paint": [1, 0, 0], "texture": {"scale": 0.1}})"), base);
  EXPECT_NE(key_of(R"({"seeds": 8, "paint": [1, 0, 0], "texture": {"scale": 0.2}})"), base);
  EXPECT_EQ(key_of(R"({"seeds": 8, "paint": [0, 0, 1], "texture": {"scale": 0.1}})"), base);
  EXPECT_EQ(key_of(R"({"seeds": 8, "paint": [1, 0, 0], "texture": {"scale": 0.1}, "opacity": 0.9})"), base);
}

TEST(PreparedParameters, ADefaultWrittenOutIsTheSameKeyAsLeftOut) {
  EXPECT_EQ(key_of(R"({"seeds": 8})"), key_of("{}"));
  EXPECT_EQ(key_of(R"({"seeds": 8.0})"), key_of("{}"));
  EXPECT_EQ(key_of("null"), key_of("{}"));
  EXPECT_NE(key_of(R"({"seeds": 7})"), key_of("{}"));
}

}  // namespace
}  // namespace limner
