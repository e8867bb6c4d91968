// The preview's parameter schema, made from the parameter declarations: every
// key of a document is listed, with the declared defaults and limits (which
// the readers use), a description and a usable slider; absent optional
// objects are opened up; the default watercolor layers can be made explicit
// without changing a pixel.
#include "support/test_paths.h"
#include "serve/parameter_schema.h"

#include "look/look.h"
#include "look/watercolor_parameters.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace limner {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> example_scenes() {
  std::vector<fs::path> scenes;
  for (const auto& file : fs::recursive_directory_iterator(testing::source_dir() / "examples"))
    if (file.is_regular_file() && file.path().extension() == ".json") scenes.push_back(file.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

std::shared_ptr<JsonDocument> document_of(const std::string& text) { return JsonDocument::parse_text(text, "test.json"); }

const Json* entry_at(const Json& schema, const std::string& path) {
  for (const Json& entry : schema)
    if (entry["path"] == path) return &entry;
  return nullptr;
}

// Every value the document gives that is not a container of further keys:
// objects and arrays of objects are walked into, anything else is a leaf.
void collect_leaves(const Json& value, const JsonPointer& at, std::vector<JsonPointer>& leaves) {
  const bool array_of_objects = value.is_array() && !value.empty() &&
                                std::all_of(value.begin(), value.end(), [](const Json& v) { return v.is_object(); });
  if (value.is_object()) {
    for (const auto& [key, member] : value.items()) collect_leaves(member, at / key, leaves);
  } else if (array_of_objects) {
    for (size_t i = 0; i < value.size(); ++i) collect_leaves(value[i], at / i, leaves);
  } else if (!at.empty()) {
    leaves.push_back(at);
  }
}

// The leaf is an entry, or lies inside a paint or raw-JSON entry that stands for it.
bool covered(const Json& schema, const JsonPointer& leaf) {
  const std::string path = leaf.to_string();
  for (const Json& entry : schema) {
    const std::string entry_path = entry["path"];
    if (entry_path == path) return true;
    if ((entry["type"] == "paint" || entry["type"] == "json") && path.rfind(entry_path + "/", 0) == 0) return true;
  }
  return false;
}

void expect_complete(const std::shared_ptr<JsonDocument>& document, const std::string& name) {
  const Json schema = build_parameter_schema(document);
  ASSERT_TRUE(schema.is_array()) << name;
  EXPECT_FALSE(schema.empty()) << name;
  std::vector<JsonPointer> leaves;
  collect_leaves(document->root(), JsonPointer(), leaves);
  for (const JsonPointer& leaf : leaves) EXPECT_TRUE(covered(schema, leaf)) << name << ": " << leaf.to_string();
  // Panels: between two keys of one object only keys inside that object.
  std::map<std::string, size_t> last_of_group;
  for (size_t k = 0; k < schema.size(); ++k) {
    const std::string group = schema[k]["group"];
    const auto last = last_of_group.find(group);
    if (last != last_of_group.end())
      for (size_t between = last->second + 1; between < k; ++between)
        EXPECT_EQ(schema[between]["path"].get<std::string>().rfind(group + "/", 0), 0u)
            << name << ": " << schema[between]["path"] << " between keys of " << group;
    last_of_group[group] = k;
  }
  for (const Json& entry : schema) {
    EXPECT_FALSE(entry["description"].get<std::string>().empty()) << name << ": no description for " << entry["path"];
    const std::string type = entry["type"];
    EXPECT_NE(type, "key") << name << ": " << entry["path"];
    EXPECT_EQ(entry["group"], JsonPointer(entry["path"].get<std::string>()).parent_pointer().to_string());
    if (type == "number" || type == "integer") {
      ASSERT_TRUE(entry.contains("slider_min") && entry.contains("slider_max") && entry.contains("step"))
          << name << ": " << entry["path"];
      EXPECT_LT(entry["slider_min"].get<double>(), entry["slider_max"].get<double>()) << name << ": " << entry["path"];
      EXPECT_GT(entry["step"].get<double>(), 0.0) << name << ": " << entry["path"];
      if (entry.contains("min")) EXPECT_GE(entry["slider_min"].get<double>(), entry["min"].get<double>()) << entry["path"];
    }
    if (type == "choice") {
      EXPECT_FALSE(entry["choices"].empty()) << name << ": " << entry["path"];
      if (entry["default"].is_string() && !entry["default"].get<std::string>().empty())
        EXPECT_NE(std::find(entry["choices"].begin(), entry["choices"].end(), entry["default"]), entry["choices"].end())
            << name << ": " << entry["path"];
    }
  }
}

TEST(ParameterSchema, EveryKeyOfTheDemoIsListedWithADescription) {
  expect_complete(demo_scene_document(), "demo");
}

TEST(ParameterSchema, EveryKeyOfEveryExampleIsListedWithADescription) {
  const std::vector<fs::path> scenes = example_scenes();
  ASSERT_GT(scenes.size(), 20u);
  for (const fs::path& scene : scenes) expect_complete(read_scene_document(scene), scene.filename().string());
}

TEST(ParameterSchema, DemoEntriesArePlacedAndTyped) {
  const Json schema = build_parameter_schema(demo_scene_document());
  const Json* k_diffuse = entry_at(schema, "/styles/watercolor/layers/0/k_diffuse");
  ASSERT_NE(k_diffuse, nullptr);
  EXPECT_EQ((*k_diffuse)["group"], "/styles/watercolor/layers/0");
  EXPECT_EQ((*k_diffuse)["key"], "k_diffuse");
  EXPECT_EQ((*k_diffuse)["type"], "number");
  EXPECT_EQ((*k_diffuse)["value"], 0.45);
  EXPECT_FALSE((*k_diffuse)["geometry"].get<bool>());

  const Json* paint = entry_at(schema, "/styles/watercolor/layers/1/paint");
  ASSERT_NE(paint, nullptr);
  EXPECT_EQ((*paint)["type"], "paint");
  EXPECT_EQ((*paint)["default"], kFromMaterialPaint);  // every layer's paint: the material's, as documented
  EXPECT_EQ((*paint)["value"], "french_ultramarine");

  const Json* follow = entry_at(schema, "/styles/watercolor/layers/1/texture/follow");
  ASSERT_NE(follow, nullptr);
  EXPECT_EQ((*follow)["type"], "choice");
  EXPECT_EQ((*follow)["choices"], Json::parse(R"(["max", "min"])"));
  EXPECT_TRUE((*follow)["geometry"].get<bool>());  // keys the LIC texture cache

  const Json* subdivision = entry_at(schema, "/objects/0/subdivision");
  ASSERT_NE(subdivision, nullptr);
  EXPECT_EQ((*subdivision)["type"], "integer");
  EXPECT_TRUE((*subdivision)["geometry"].get<bool>());
  const Json* intensity = entry_at(schema, "/lights/1/intensity");
  ASSERT_NE(intensity, nullptr);
  EXPECT_FALSE((*intensity)["geometry"].get<bool>());

  const Json* kind = entry_at(schema, "/styles/watercolor/layers/0/kind");
  ASSERT_NE(kind, nullptr);
  EXPECT_TRUE((*kind)["default"].is_null());  // required
  EXPECT_EQ(entry_at(schema, "/paints"), nullptr);  // absent, and nothing to list inside

  const Json* look = entry_at(schema, "/styles/watercolor/look");
  ASSERT_NE(look, nullptr);
  EXPECT_EQ((*look)["type"], "choice");
  const Json* style = entry_at(schema, "/objects/0/style");
  ASSERT_NE(style, nullptr);
  EXPECT_EQ((*style)["type"], "choice");
  EXPECT_EQ((*style)["choices"], Json::parse(R"(["", "watercolor"])"));
}

// The documented hard ranges (docs/scene-format.md, docs/watercolor.md) as the readers enforce them.
TEST(ParameterSchema, HardLimitsAreTheReadersOwn) {
  const Json schema = build_parameter_schema(demo_scene_document());
  const Json* k_specular = entry_at(schema, "/styles/watercolor/layers/0/k_specular");
  ASSERT_NE(k_specular, nullptr);
  EXPECT_EQ((*k_specular)["min"], 0.0);
  EXPECT_EQ((*k_specular)["max"], 1.0);
  const Json* spp = entry_at(schema, "/render/spp");
  ASSERT_NE(spp, nullptr);
  EXPECT_EQ((*spp)["min"], 1.0);
  EXPECT_EQ((*spp)["max"], 65536.0);
  const Json* subdivision = entry_at(schema, "/objects/0/subdivision");
  ASSERT_NE(subdivision, nullptr);
  EXPECT_EQ((*subdivision)["max"], 6.0);
  const Json* fov = entry_at(schema, "/camera/fov");
  ASSERT_NE(fov, nullptr);
  EXPECT_EQ((*fov)["max"], 179.0);
  const Json* k_diffuse = entry_at(schema, "/styles/watercolor/layers/0/k_diffuse");
  ASSERT_NE(k_diffuse, nullptr);
  EXPECT_FALSE(k_diffuse->contains("max"));  // open above: the slider still has an end
  EXPECT_GT((*k_diffuse)["slider_max"].get<double>(), 0.45);
}

TEST(ParameterSchema, AbsentOptionalObjectsAreOpenedUp) {
  const Json schema = build_parameter_schema(demo_scene_document());
  const Json* softening = entry_at(schema, "/styles/watercolor/layers/0/edge_softening");
  ASSERT_NE(softening, nullptr);
  EXPECT_EQ((*softening)["type"], "object");
  EXPECT_TRUE((*softening)["value"].is_null());
  const Json* amount = entry_at(schema, "/styles/watercolor/layers/0/edge_softening/amount");
  ASSERT_NE(amount, nullptr);
  EXPECT_TRUE((*amount)["value"].is_null());
  EXPECT_EQ((*amount)["default"], 1.0);  // docs/watercolor.md: 1 when the object is given
  // Nested two deep: texture (present) → gain_before (absent) → gain.
  const Json* gain = entry_at(schema, "/styles/watercolor/layers/1/texture/gain_before/gain");
  ASSERT_NE(gain, nullptr);
  EXPECT_TRUE((*gain)["geometry"].get<bool>());
  const Json* seeds = entry_at(schema, "/styles/watercolor/orientation/seeds");
  ASSERT_NE(seeds, nullptr);
  EXPECT_TRUE((*seeds)["geometry"].get<bool>());
  // A present object says so.
  const Json* texture = entry_at(schema, "/styles/watercolor/layers/0/texture");
  ASSERT_NE(texture, nullptr);
  EXPECT_TRUE((*texture)["value"].is_object());
  // A transform (a matrix is one raw value) and, in a scene without one, the camera.
  EXPECT_NE(entry_at(schema, "/objects/0/transform/rotate"), nullptr);
  const Json transforms =
      build_parameter_schema(read_scene_document(testing::source_dir() / "examples/basics/transforms.json"));
  const Json* matrix = entry_at(transforms, "/objects/2/transform");
  ASSERT_NE(matrix, nullptr);
  EXPECT_EQ((*matrix)["type"], "json");
  const Json* uniform = entry_at(transforms, "/objects/0/transform/scale");
  ASSERT_NE(uniform, nullptr);
  EXPECT_EQ((*uniform)["default"], 1.0);
  const Json framed = build_parameter_schema(document_of(R"({
    "objects": [{"mesh": "builtin:sphere", "style": "oil"}],
    "styles": {"oil": {"look": "painterly"}}})"));
  const Json* camera = entry_at(framed, "/camera");
  ASSERT_NE(camera, nullptr);
  EXPECT_TRUE((*camera)["value"].is_null());
  const Json* fov = entry_at(framed, "/camera/fov");
  ASSERT_NE(fov, nullptr);
  EXPECT_EQ((*fov)["default"], 40.0);
  EXPECT_NE(entry_at(framed, "/styles/oil/strokes/jitter/rotation"), nullptr);
  EXPECT_NE(entry_at(framed, "/styles/oil/depth_cue/far"), nullptr);
  const Json* projection = entry_at(framed, "/styles/oil/uv/projection");
  ASSERT_NE(projection, nullptr);
  EXPECT_TRUE((*projection)["geometry"].get<bool>());
}

// A default that depends on another key of the object follows it; one the
// reader derives from other values is null, and the description says what it is.
TEST(ParameterSchema, DefaultsFollowOtherValuesAsTheReaderDoes) {
  const Json schema = build_parameter_schema(demo_scene_document());
  const Json* background = entry_at(schema, "/render/background");
  ASSERT_NE(background, nullptr);
  EXPECT_EQ((*background)["type"], "color");
  EXPECT_TRUE((*background)["default"].is_null());  // docs/scene-format.md: the paper
  EXPECT_NE((*background)["description"].get<std::string>().find("paper"), std::string::npos);
  const Json* seed = entry_at(schema, "/styles/watercolor/layers/1/texture/seed");
  ASSERT_NE(seed, nullptr);
  EXPECT_TRUE((*seed)["default"].is_null());  // docs/watercolor.md: the layer's index
  EXPECT_NE((*seed)["description"].get<std::string>().find("index"), std::string::npos);
  const Json* radius = entry_at(schema, "/render/filter_radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ((*radius)["default"], 1.0);  // docs/scene-format.md: tent 1.0, box 0.5
  auto box = demo_scene_document();
  box->root()["render"]["filter"] = "box";
  const Json boxed = build_parameter_schema(box);
  ASSERT_NE(entry_at(boxed, "/render/filter_radius"), nullptr);
  EXPECT_EQ((*entry_at(boxed, "/render/filter_radius"))["default"], 0.5);
  // docs/watercolor.md: a brush layer's texture strength is 1, a wash's 0.5.
  const Json brush = build_parameter_schema(
      read_scene_document(testing::source_dir() / "examples/watercolor/fig06-brush-layer.json"));
  bool brush_seen = false;
  for (const Json& entry : brush) {
    const std::string path = entry["path"];
    if (path.size() < 18 || path.substr(path.size() - 17) != "/texture/strength") continue;
    const JsonPointer layer = JsonPointer(path).parent_pointer().parent_pointer();
    const Json* kind = entry_at(brush, layer.to_string() + "/kind");
    ASSERT_NE(kind, nullptr) << path;
    EXPECT_EQ(entry["default"], (*kind)["value"] == "brush" ? 1.0 : 0.5) << path;
    brush_seen = brush_seen || (*kind)["value"] == "brush";
  }
  EXPECT_TRUE(brush_seen);
}

// Each entry carries the units its declaration gives.
TEST(ParameterSchema, EntriesCarryTheirUnits) {
  const Json schema = build_parameter_schema(demo_scene_document());
  const Json* width = entry_at(schema, "/render/width");
  ASSERT_NE(width, nullptr);
  EXPECT_EQ((*width)["units"], "pixels");
  const Json* length = entry_at(schema, "/styles/watercolor/layers/0/texture/length");
  ASSERT_NE(length, nullptr);
  EXPECT_EQ((*length)["units"], "fractions of the object's size");
  const Json* spp = entry_at(schema, "/render/spp");
  ASSERT_NE(spp, nullptr);
  EXPECT_FALSE(spp->contains("units"));
}

TEST(ParameterSchema, ObjectPaintsAreOneEntry) {
  const Json schema = build_parameter_schema(document_of(R"({
    "objects": [{"mesh": "builtin:sphere", "style": "wc"}],
    "paints": {"indigo": {"K": [1.2, 1.0, 0.35], "S": [0.02, 0.02, 0.05]}},
    "styles": {"wc": {"look": "watercolor", "layers": [
      {"kind": "diffuse", "paint": {"over_white": "#8aa830", "over_black": "#141f05"}}]}}})"));
  const Json* paint = entry_at(schema, "/styles/wc/layers/0/paint");
  ASSERT_NE(paint, nullptr);
  EXPECT_EQ((*paint)["type"], "paint");
  EXPECT_EQ(entry_at(schema, "/styles/wc/layers/0/paint/over_white"), nullptr);
  const Json* indigo = entry_at(schema, "/paints/indigo");
  ASSERT_NE(indigo, nullptr);
  EXPECT_EQ((*indigo)["type"], "paint");
  EXPECT_EQ(entry_at(schema, "/paints/indigo/K"), nullptr);
}

// Loads as `limner render` does: the scene, then every style's look.
void load_with_looks(const std::shared_ptr<JsonDocument>& document) {
  const SceneDesc scene = load_scene_document(document);
  for (const StyleDesc& style : scene.styles) create_look(style.look, style.params, LookContext{&scene}, style.params.location());
}

// `folder`: where the scene's relative paths (an imported glTF file) lead.
bool loads(const Json& root, const fs::path& folder = {}) {
  try {
    load_with_looks(JsonDocument::from_json(root, "switched.json", folder));
    return true;
  } catch (const Error&) {
    return false;
  }
}

std::vector<std::string> strings_of(const Json& array) { return array.get<std::vector<std::string>>(); }

// A choice that decides which keys its object holds names the keys every
// choice accepts; a phong style switched to watercolor keeps only its look.
TEST(ParameterSchema, KindSwitchingChoicesNameTheKeysEveryKindAccepts) {
  const auto phong = read_scene_document(testing::source_dir() / "examples/basics/teapot-phong.json");
  const Json schema = build_parameter_schema(phong);
  const Json* look = entry_at(schema, "/styles/porcelain/look");
  ASSERT_NE(look, nullptr);
  ASSERT_TRUE(look->value("switches_kind", false));
  // phong's colours, watercolor's layers and painterly's strokes have nothing in common but
  // the line layer every look can draw (docs/lines.md).
  EXPECT_EQ(strings_of((*look)["common_keys"]), (std::vector<std::string>{"lines", "look"}));
  // Every light has a name, a colour, an intensity and shadows (docs/scene-format.md).
  const Json* type = entry_at(schema, "/lights/0/type");
  ASSERT_NE(type, nullptr);
  ASSERT_TRUE(type->value("switches_kind", false));
  EXPECT_EQ(strings_of((*type)["common_keys"]),
            (std::vector<std::string>{"color", "intensity", "name", "shadows", "type"}));
  // Both camera types read fov and height: nothing to drop.
  const Json* camera_type = entry_at(schema, "/camera/type");
  ASSERT_NE(camera_type, nullptr);
  EXPECT_FALSE(camera_type->contains("switches_kind"));

  // The bug this is for: the choice alone leaves the old kind's keys, which are refused.
  Json watercolor = phong->root();
  watercolor["styles"]["porcelain"]["look"] = "watercolor";
  EXPECT_FALSE(loads(watercolor));
  Json point = phong->root();
  point["lights"][0]["type"] = "point";
  EXPECT_FALSE(loads(point));

  // Every layer kind has a paint, a texture, a thickness gain, edge softening and media effects (docs/watercolor.md).
  const Json demo = build_parameter_schema(demo_scene_document());
  const Json* kind = entry_at(demo, "/styles/watercolor/layers/0/kind");
  ASSERT_NE(kind, nullptr);
  ASSERT_TRUE(kind->value("switches_kind", false));
  EXPECT_EQ(strings_of((*kind)["common_keys"]),
            (std::vector<std::string>{"edge_softening", "effects", "kind", "paint", "texture", "thickness_gain"}));
  for (const char* same : {"/styles/watercolor/layers/0/texture/follow", "/objects/0/style"}) {
    const Json* entry = entry_at(demo, same);
    ASSERT_NE(entry, nullptr) << same;
    EXPECT_FALSE(entry->contains("switches_kind")) << same;
  }
}

// In every example, an object switched to any other choice of a kind switch,
// keeping only the keys every choice accepts, loads.
TEST(ParameterSchema, AKindSwitchKeepingTheCommonKeysLoads) {
  int switches = 0;
  for (const fs::path& scene : example_scenes()) {
    const auto document = read_scene_document(scene);
    Json root = document->root();
    root.erase("animation");  // a track may set a key of the old kind (a light's direction): the user's to resolve
    for (const Json& entry : build_parameter_schema(document)) {
      if (!entry.value("switches_kind", false)) continue;
      const JsonPointer group(entry["group"].get<std::string>());
      const Json& object = root.at(group);
      for (const Json& choice : entry["choices"]) {
        if (choice == object.value(entry["key"].get<std::string>(), Json())) continue;
        Json kept = Json::object();
        for (const std::string& key : strings_of(entry["common_keys"]))
          if (object.contains(key)) kept[key] = object[key];
        kept[entry["key"].get<std::string>()] = choice;
        Json switched = root;
        switched[group] = kept;
        EXPECT_TRUE(loads(make_watercolor_layers_explicit(*JsonDocument::from_json(switched, "s.json"))->root(),
                          scene.parent_path()))
            << scene.filename() << ": " << entry["path"] << " = " << choice;
        ++switches;
      }
    }
  }
  EXPECT_GT(switches, 50);
}

// A key an animation track sets at the frame shown says so, with the track.
TEST(ParameterSchema, KeysAnAnimationTrackSetsAreMarked) {
  const Json turntable = build_parameter_schema(
      read_scene_document(testing::source_dir() / "examples/animation/turntable-watercolor.json"));
  auto tracks_of = [](const Json& schema, const std::string& path) {
    const Json* entry = entry_at(schema, path);
    EXPECT_NE(entry, nullptr) << path;
    if (!entry) return Json();
    EXPECT_EQ((*entry)["animated"].get<bool>(), entry->contains("animation_tracks")) << path;
    return entry->value("animation_tracks", Json::array());
  };
  // The file's tracks: 0 objects.0.transform.rotate, 1 lights.0.direction, 2 lights.0.color.
  EXPECT_EQ(tracks_of(turntable, "/objects/0/transform/rotate"), Json::parse("[0]"));
  EXPECT_EQ(tracks_of(turntable, "/lights/0/direction"), Json::parse("[1]"));
  EXPECT_EQ(tracks_of(turntable, "/lights/0/color"), Json::parse("[2]"));
  EXPECT_EQ(tracks_of(turntable, "/lights/0/intensity"), Json::array());
  EXPECT_EQ(tracks_of(turntable, "/lights/1/intensity"), Json::array());
  EXPECT_EQ(tracks_of(turntable, "/objects/0/transform"), Json::array());  // its other keys stay editable

  // A track of a whole object animates every key in it; one of a coordinate, the vector.
  const Json partial = build_parameter_schema(document_of(R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional"}, {"type": "ambient", "intensity": 0.2}],
    "objects": [{"mesh": "builtin:sphere"}],
    "animation": {"frames": [1, 10], "tracks": [
      {"path": "camera.position.1", "keys": [[1, 1], [10, 2]]},
      {"path": "lights.1", "interpolation": "step", "keys": [[1, {"type": "ambient", "intensity": 0.1}]]}]}})"));
  EXPECT_EQ(tracks_of(partial, "/camera/position"), Json::parse("[0]"));
  EXPECT_EQ(tracks_of(partial, "/camera/look_at"), Json::array());
  EXPECT_EQ(tracks_of(partial, "/lights/1/intensity"), Json::parse("[1]"));
  EXPECT_EQ(tracks_of(partial, "/lights/0/direction"), Json::array());
  for (const Json& entry : build_parameter_schema(demo_scene_document()))
    EXPECT_FALSE(entry["animated"].get<bool>()) << entry["path"];
}

TEST(ParameterSchema, TheDocumentIsNotChangedAndABadOneIsAnError) {
  const auto document = demo_scene_document();
  const Json before = document->root();
  build_parameter_schema(document);
  EXPECT_EQ(document->root(), before);
  EXPECT_THROW(build_parameter_schema(document_of(R"({"objects": [{"mesh": "builtin:cube", "subdivison": 1}]})")),
               Error);
}

TEST(ParameterSchema, TheSameDocumentGivesTheSameSchema) {
  EXPECT_EQ(build_parameter_schema(demo_scene_document()), build_parameter_schema(demo_scene_document()));
}

ImageBuffer render_small(const std::shared_ptr<JsonDocument>& document) {
  Json& render = document->root()["render"];
  render["width"] = 40;
  render["height"] = 30;
  render["spp"] = 1;
  const SceneDesc scene = load_scene_document(document);
  const RenderScene render_scene(scene);
  return render_image(render_scene, RenderOptions{});
}

void expect_same_pixels(const ImageBuffer& a, const ImageBuffer& b, const std::string& name) {
  ASSERT_EQ(a.width(), b.width()) << name;
  ASSERT_EQ(a.height(), b.height()) << name;
  ASSERT_EQ(a.channel_names(), b.channel_names()) << name;
  size_t differing = 0;
  for (size_t i = 0; i < a.data().size(); ++i) differing += a.data()[i] != b.data()[i];
  EXPECT_EQ(differing, 0u) << name;
}

// Writing every listed default into the document changes no pixel: the
// defaults are what the renderer uses. (Colours are left out: "#rrggbb"
// rounds a linear fallback.)
TEST(ParameterSchema, WritingTheDefaultsOutChangesNoPixel) {
  std::vector<std::pair<std::string, std::shared_ptr<JsonDocument>>> scenes = {{"demo", demo_scene_document()}};
  for (const char* example : {"watercolor/fig06-brush-layer.json", "painterly/pigments.json", "basics/lights.json"})
    scenes.emplace_back(example, read_scene_document(testing::source_dir() / "examples" / example));
  for (const auto& [name, document] : scenes) {
    const Json schema = build_parameter_schema(document);
    auto filled = std::make_shared<JsonDocument>(*document);
    int written = 0;
    for (const Json& entry : schema) {
      const std::string type = entry["type"];
      if (!entry["value"].is_null() || entry["default"].is_null() || type == "object" || type == "color") continue;
      const JsonPointer group(entry["group"].get<std::string>());
      if (!filled->root().contains(group) || !filled->root()[group].is_object()) continue;  // an absent object
      filled->root()[JsonPointer(entry["path"].get<std::string>())] = entry["default"];
      ++written;
    }
    EXPECT_GT(written, 10) << name;
    expect_same_pixels(render_small(std::make_shared<JsonDocument>(*document)), render_small(filled), name);
  }
}

TEST(ParameterSchema, ExplicitDefaultLayersRenderTheSame) {
  const auto implicit_layers = document_of(R"({
    "camera": {"position": [0, 0.4, 3.2], "look_at": [0, 0, 0], "fov": 40},
    "objects": [{"mesh": "builtin:torus", "subdivision": 1, "style": "wc"},
                {"mesh": "builtin:sphere", "style": "shiny", "transform": {"translate": [1.6, 0, 0], "scale": 0.3}}],
    "styles": {"wc": {"look": "watercolor"}, "shiny": {"look": "phong"}}})");
  const auto explicit_layers = make_watercolor_layers_explicit(*implicit_layers);
  EXPECT_FALSE(implicit_layers->root()["styles"]["wc"].contains("layers"));  // the original is not changed
  ASSERT_TRUE(explicit_layers->root()["styles"]["wc"].contains("layers"));
  EXPECT_EQ(explicit_layers->root()["styles"]["wc"]["layers"], default_watercolor_layers_json());
  EXPECT_FALSE(explicit_layers->root()["styles"]["shiny"].contains("layers"));
  expect_same_pixels(render_small(std::make_shared<JsonDocument>(*implicit_layers)),
                     render_small(std::make_shared<JsonDocument>(*explicit_layers)), "default layers");

  // And now they can be edited.
  const Json schema = build_parameter_schema(explicit_layers);
  const Json* gain = entry_at(schema, "/styles/wc/layers/1/thickness_gain/gain");
  ASSERT_NE(gain, nullptr);
  EXPECT_EQ((*gain)["value"], 0.65);
  EXPECT_EQ(entry_at(build_parameter_schema(implicit_layers), "/styles/wc/layers/0/kind"), nullptr);
}

}  // namespace
}  // namespace limner
