// Styles reach imported objects: by object name, material name and glob
// ("assign"), through an import entry's own keys, and through the style named
// "default"; --set reaches them; an assignment that matches nothing and a
// style that paints nothing are errors with their location and a suggestion.
#include "material/material_test_files.h"
#include "scene/style_assignment.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using testing::scene_from_json;

// Three quads: HelmetShell (Leather), HelmetVisor (Glass), Stand (Leather).
fs::path helmet_file(const fs::path& dir) {
  testing::GltfBuilder gltf;
  const int position = gltf.add_vec3({-1, -1, 0, 1, -1, 0, 1, 1, 0});
  const int indices = gltf.add_indices(std::vector<uint16_t>{0, 1, 2}, testing::kGltfUnsignedShort);
  gltf.doc["materials"] = json::array({{{"name", "Leather"}}, {{"name", "Glass"}}});
  gltf.add_mesh("shell", {{"attributes", {{"POSITION", position}}}, {"indices", indices}, {"material", 0}});
  gltf.add_mesh("visor", {{"attributes", {{"POSITION", position}}}, {"indices", indices}, {"material", 1}});
  const int shell = gltf.add_node({{"name", "HelmetShell"}, {"mesh", 0}});
  const int visor = gltf.add_node({{"name", "HelmetVisor"}, {"mesh", 1}, {"translation", {0, 0, 1}}});
  const int stand = gltf.add_node({{"name", "Stand"}, {"mesh", 0}, {"translation", {0, -2, 0}}});
  gltf.set_scene({shell, visor, stand});
  return gltf.write_gltf(dir / "helmet.gltf");
}

std::string scene_text(const fs::path& file, const std::string& rest) {
  return R"({"import": ")" + file.string() + R"(", )" + rest + "}";
}

const ObjectDesc& object_named(const SceneDesc& scene, const std::string& name) {
  for (const ObjectDesc& object : scene.objects)
    if (object.name == name) return object;
  throw std::runtime_error("no object " + name);
}

std::string load_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    scene_from_json(text, overrides);
  } catch (const Error& error) {
    return error.formatted();
  }
  return "";
}

class StyleAssignment : public ::testing::Test {
 protected:
  void SetUp() override { file_ = helmet_file(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_ = testing::material_test_dir("assign");
  fs::path file_;
};

TEST_F(StyleAssignment, ByObjectNameGlobAndMaterialNameLaterEntriesWinning) {
  const SceneDesc scene = scene_from_json(scene_text(file_, R"(
    "styles": {"wc": {"look": "watercolor"}, "oil": {"look": "painterly", "uv": {"projection": "planar"}}, "glass": {"look": "phong"}},
    "assign": [{"material": "Leather", "style": "oil", "subdivision": 1},
               {"objects": "Helmet*", "style": "wc"},
               {"objects": "HelmetVisor", "material": "Gl?ss", "style": "glass", "transform": {"translate": [0, 5, 0]}}])"));
  EXPECT_EQ(object_named(scene, "HelmetShell").style, "wc");  // Leather, then Helmet*
  EXPECT_EQ(object_named(scene, "HelmetShell").subdivision, 1);
  EXPECT_EQ(object_named(scene, "Stand").style, "oil");
  EXPECT_EQ(object_named(scene, "Stand").subdivision, 1);
  const ObjectDesc& visor = object_named(scene, "HelmetVisor");
  EXPECT_EQ(visor.style, "glass");
  EXPECT_EQ(visor.subdivision, 0);
  // The entry's transform after the node's own translation (0, 0, 1).
  const Vec3f visor_at = visor.transform.block<3, 1>(0, 3);
  EXPECT_TRUE(visor_at.isApprox(Vec3f(0, 5, 1))) << visor_at.transpose();
}

TEST_F(StyleAssignment, ImportEntryKeysAndTheDefaultStyleReachEveryImportedObject) {
  const SceneDesc scene = scene_from_json(R"({"import": [{"file": ")" + file_.string() + R"(", "subdivision": 2,
      "transform": {"scale": 2}}], "styles": {"default": {"look": "watercolor"}}})");
  ASSERT_EQ(scene.objects.size(), 3u);
  for (const ObjectDesc& object : scene.objects) {
    EXPECT_EQ(object.style, "default");
    EXPECT_EQ(object.subdivision, 2);
  }
  const Vec3f stand_at = object_named(scene, "Stand").transform.block<3, 1>(0, 3);
  EXPECT_TRUE(stand_at.isApprox(Vec3f(0, -4, 0))) << stand_at.transpose();
}

TEST_F(StyleAssignment, SetReachesImportedObjectsThroughImportEntriesAndAssign) {
  const std::string text = R"({"import": [{"file": ")" + file_.string() + R"("}], "styles": {"wc": {"look": "watercolor"}},
      "assign": [{"objects": "*", "style": "wc"}]})";
  const SceneDesc scene = scene_from_json(text, {"import.0.subdivision=1", R"(assign.0.objects="Stand")",
                                                 R"(styles.default={"look": "painterly", "uv": {"projection": "planar"}})"});
  EXPECT_EQ(object_named(scene, "Stand").style, "wc");
  EXPECT_EQ(object_named(scene, "HelmetShell").style, "default");
  EXPECT_EQ(object_named(scene, "HelmetShell").subdivision, 1);
}

TEST_F(StyleAssignment, AnAssignmentMatchingNothingIsAnErrorWithASuggestion) {
  const std::string error = load_error(scene_text(file_, R"("styles": {"wc": {"look": "watercolor"}},
      "assign": [{"objects": "HelmetShell", "style": "wc"}, {"objects": "Helmt*", "style": "wc"}])"));
  EXPECT_NE(error.find("assign[1].objects"), std::string::npos) << error;
  EXPECT_NE(error.find("no object matches 'Helmt*'"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean 'Helmet*'?"), std::string::npos) << error;
  EXPECT_NE(error.find("test.json:"), std::string::npos) << error;
  const std::string material = load_error(scene_text(file_, R"("styles": {"wc": {"look": "watercolor"}},
      "assign": [{"material": "Lether", "style": "wc"}])"));
  EXPECT_NE(material.find("did you mean 'Leather'?"), std::string::npos) << material;
}

TEST_F(StyleAssignment, AStyleThatPaintsNoObjectIsAnErrorSayingHowToUseIt) {
  const std::string error = load_error(scene_text(file_, R"("styles": {"wc": {"look": "watercolor"}})"));
  EXPECT_NE(error.find("style 'wc' paints no object"), std::string::npos) << error;
  EXPECT_NE(error.find("styles.wc"), std::string::npos) << error;
  EXPECT_NE(error.find("\"default\""), std::string::npos) << error;
}

TEST_F(StyleAssignment, AnUnknownStyleInAnAssignmentIsAnErrorWithASuggestion) {
  const std::string error = load_error(scene_text(file_, R"("styles": {"watercolor": {"look": "watercolor"}},
      "assign": [{"objects": "*", "style": "watercolr"}])"));
  EXPECT_NE(error.find("unknown style 'watercolr' — did you mean 'watercolor'?"), std::string::npos) << error;
  EXPECT_NE(error.find("assign[0].style"), std::string::npos) << error;
}

TEST(GlobMatches, ShellGlobs) {
  EXPECT_TRUE(glob_matches("Helmet*", "HelmetShell"));
  EXPECT_TRUE(glob_matches("*", ""));
  EXPECT_TRUE(glob_matches("Gl?ss", "Glass"));
  EXPECT_TRUE(glob_matches("[HS]*", "Stand"));
  EXPECT_FALSE(glob_matches("Helmet*", "helmetShell"));
  EXPECT_FALSE(glob_matches("Helmet", "HelmetShell"));
}

}  // namespace
}  // namespace limner
