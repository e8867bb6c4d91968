// Every look's shade() is a sequence of named stages (Look::stage_names):
// the painterly look's in Pal 2004's order (ch. IV: underpainting, outline,
// overpainting strokes, bump, compositing), the watercolor's in Lum & Ma
// 2001's (§5 lighting, §4 texture, the layer's thickness, Kubelka–Munk
// mixing), and each look's docs page lists exactly its stages, in order.
#include "core/json_document.h"
#include "look/look.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace limner {
namespace {

std::unique_ptr<Look> make_look(const std::string& name) {
  auto document = JsonDocument::parse_text("{}", "style.json");
  const Parameters params(document, JsonPointer());
  return create_look(name, params, LookContext{}, params.location());
}

// The page that documents each look.
const std::map<std::string, std::string>& look_pages() {
  static const std::map<std::string, std::string> pages = {{"phong", "docs/scene-format.md"},
                                                            {"watercolor", "docs/watercolor.md"},
                                                            {"painterly", "docs/painterly.md"},
                                                            {"lines", "docs/lines.md"}};
  return pages;
}

// The numbered list after "Shading stages of `look`" on `page` (before the
// next heading): each item's first `name`, in order.
std::vector<std::string> documented_stages(const std::string& page, const std::string& look) {
  std::ifstream in(testing::source_dir() / page);
  EXPECT_TRUE(in) << page;
  std::string line;
  const std::string marker = "Shading stages of `" + look + "`";
  while (std::getline(in, line) && line.find(marker) == std::string::npos) {
  }
  std::vector<std::string> stages;
  const std::regex item(R"(^\d+\. `([^`]+)`)");
  while (std::getline(in, line)) {
    std::smatch match;
    if (std::regex_search(line, match, item)) {
      stages.push_back(match[1]);
      continue;
    }
    if (stages.empty() && line.rfind('#', 0) != 0) continue;  // the sentence before the list
    if (!stages.empty() && line.rfind("   ", 0) == 0) continue;  // an item's continuation
    break;
  }
  return stages;
}

TEST(LookStages, EveryLookNamesItsStagesOnceEach) {
  for (const std::string& name : look_names()) {
    const std::vector<std::string> stages = make_look(name)->stage_names();
    EXPECT_FALSE(stages.empty()) << name;
    EXPECT_EQ(std::set<std::string>(stages.begin(), stages.end()).size(), stages.size()) << name;
  }
}

TEST(LookStages, PainterlyFollowsPalsOrder) {
  EXPECT_EQ(make_look("painterly")->stage_names(),
            (std::vector<std::string>{"underpainting", "outline", "strokes", "bump", "compositing"}));
}

TEST(LookStages, WatercolorFollowsLumAndMasOrder) {
  EXPECT_EQ(make_look("watercolor")->stage_names(),
            (std::vector<std::string>{"lighting", "texture", "thickness", "mixing"}));
}

TEST(LookStages, EveryLooksPageListsExactlyItsStagesInOrder) {
  for (const std::string& name : look_names()) {
    ASSERT_TRUE(look_pages().count(name)) << "no docs page known for look '" << name << "'";
    const std::string& page = look_pages().at(name);
    EXPECT_EQ(documented_stages(page, name), make_look(name)->stage_names())
        << page << " should list the stages of `" << name << "` after \"Shading stages of `" << name << "`\"";
  }
}

}  // namespace
}  // namespace limner
