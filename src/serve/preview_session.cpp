#include "serve/preview_session.h"

#include "core/color.h"
#include "core/file_confinement.h"
#include "io/atomic_file.h"
#include "look/watercolor_parameters.h"
#include "io/image_writer.h"
#include "pigment/builtin_paints.h"
#include "pigment/kubelka_munk.h"
#include "pigment/paint_library.h"
#include "render/render_scene.h"
#include "render/renderer.h"
#include "scene/animation.h"
#include "scene/scene_loader.h"
#include "serve/aov_display.h"
#include "serve/parameter_schema.h"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace limner {

namespace fs = std::filesystem;
using OrderedJson = nlohmann::ordered_json;

namespace {

constexpr size_t kCachedImages = 48;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

// A document the page shows with the keys in their file order: the text is
// parsed once more into an order-keeping JSON value.
std::string pretty(const OrderedJson& document) { return document.dump(2) + "\n"; }

// A float as the shortest decimal that reads back to it (2.3f as 2.3, not 2.299999952316284).
double shortest(float value) {
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, value);
  return std::strtod(std::string(text, written.ptr).c_str(), nullptr);
}

OrderedJson vector_json(const Vec3f& v) { return OrderedJson::array({shortest(v.x()), shortest(v.y()), shortest(v.z())}); }

// Errors about a request name the part of it that is wrong.
SourceLocation request_part(const std::string& part) {
  SourceLocation where;
  where.file = part;
  return where;
}

// The camera the scene in `file` renders with (its own, a file's or the
// automatic one); absent when it does not load (the session reports why).
std::optional<CameraDesc> camera_in_use(const fs::path& file) {
  try {
    return load_scene_document(read_scene_document(file)).camera;
  } catch (const Error&) {
    return std::nullopt;
  }
}

// What the renderer uses when a scene does not say, written out so the page
// can edit it; the pixels stay the same (tested):
// - a watercolor style without `layers` paints two built-in layers;
// - a scene without lights (and no imported file that could bring its own)
//   is lit by the default lights;
// - an object without a style is shaded by phong with its defaults: it gets a
//   phong style, whose look the page can switch.
//   The default lights are placed relative to the camera (`camera`, the one
//   the scene as read uses; the default camera when absent).
OrderedJson with_editable_defaults(OrderedJson document, const std::optional<CameraDesc>& camera = std::nullopt) {
  if (!document.is_object()) return document;
  const bool no_lights = !document.contains("lights") || (document["lights"].is_array() && document["lights"].empty());
  if (no_lights && !document.contains("import"))
    document["lights"] = OrderedJson::parse(default_lights_json(camera.value_or(CameraDesc())).dump());
  if (document.contains("objects") && document["objects"].is_array() &&
      (!document.contains("styles") || document["styles"].is_object())) {
    auto unstyled = [](const OrderedJson& object) { return object.is_object() && !object.contains("style"); };
    const OrderedJson& objects = document["objects"];
    if (std::any_of(objects.begin(), objects.end(), unstyled)) {
      std::string name = "default";
      for (int n = 2; document.contains("styles") && document["styles"].contains(name); ++n) name = "default " + std::to_string(n);
      // The style goes in before the objects are walked: adding a key to the
      // document moves its values (an ordered_json keeps them in one vector),
      // which would leave a loop over document["objects"] on freed memory.
      document["styles"][name] = {{"look", "phong"}};
      for (OrderedJson& object : document["objects"])
        if (unstyled(object)) object["style"] = name;
    }
  }
  if (!document.contains("styles") || !document["styles"].is_object()) return document;
  for (auto& [name, style] : document["styles"].items())
    if (style.is_object() && style.contains("look") && style["look"] == "watercolor" && !style.contains("layers"))
      style["layers"] = OrderedJson::parse(default_watercolor_layers_json().dump());
  return document;
}

}  // namespace

PreviewSource preview_source_for_file(const fs::path& file) {
  PreviewSource source;
  const std::shared_ptr<JsonDocument> document = read_scene_document(file);
  const bool json = file.extension() == ".json";
  // A JSON scene keeps its own text (so errors point into the file, and an
  // unedited Save writes it back as it was) unless its layers had to be
  // written out; a glTF or mesh file is saved as the limner scene that imports it.
  if (json) {
    const std::string text = read_text(file);
    const OrderedJson original = OrderedJson::parse(text);
    const OrderedJson editable = with_editable_defaults(original, camera_in_use(file));
    source.document_text = editable == original ? text : pretty(editable);
    if (editable != original) source.file_text = text;
  } else {
    // The file by its name, relative to the folder the scene is saved in, so
    // the saved scene still finds it on another machine or a farm.
    OrderedJson scene = OrderedJson::parse(document->root().dump());
    const std::string name = file.filename().string();
    if (scene.contains("import")) scene["import"] = name;
    if (scene.contains("objects")) scene["objects"][0]["mesh"] = name;
    source.document_text = pretty(with_editable_defaults(scene, camera_in_use(file)));
  }
  source.label = file.filename().string();
  source.folder = canonical_path(fs::absolute(file).parent_path());
  source.save_name = json ? file.filename().string() : file.stem().string() + ".json";
  return source;
}

PreviewSource preview_source_for_demo(const fs::path& folder) {
  PreviewSource source;
  source.document_text = pretty(with_editable_defaults(OrderedJson::parse(demo_scene_json())));
  source.label = "builtin:demo";
  source.folder = canonical_path(folder);
  source.save_name = "demo.json";
  return source;
}

struct PreviewSession::Snapshot {
  uint64_t generation = 0;
  std::string text;
  std::shared_ptr<JsonDocument> base;  // as parsed, before loading changed a copy of it
  std::unique_ptr<SceneDesc> scene;
  std::vector<PreviewLevel> levels;
  // Prepared for the first preview level: what the page is told, and its first image.
  std::unique_ptr<RenderScene> render_scene;
  PreparationCache* cache = nullptr;  // the session's
  uint32_t sample_frame = 0;
  std::map<std::string, AovChannel> aovs;
  size_t layer_views = 0;
  OrderedJson description;  // what describe() returns, made once per generation

  // The first preview level is subdivided for its own size
  // (render.dicing_rate: a small image needs no more than it can show, so an
  // edit of the geometry shows its first image after a preparation of that
  // size); the others for the scene's render size, as `limner render`
  // subdivides it (preparing each level for its own size as well took twice
  // as long to the full level in the serve bench: every level's preparation
  // one after the other). Levels that come to the same subdivision share one scene.
  RenderSceneOptions options_for(size_t level) const {
    RenderSceneOptions options;
    options.cache = cache;
    if (level == 0 && levels.size() > 1) {
      options.dicing_width = levels[0].width;
      options.dicing_height = levels[0].height;
    }
    return options;
  }
  // Prepared on first use (one at a time per snapshot; other snapshots' renders go on meanwhile).
  const RenderScene& scene_for(size_t level) const {
    const RenderSceneOptions options = options_for(level);
    const std::vector<int> subdivision = RenderScene::subdivision_levels(*scene, options);
    if (subdivision == render_scene->levels()) return *render_scene;
    const std::lock_guard<std::mutex> lock(scenes_mutex);
    std::unique_ptr<RenderScene>& prepared = scenes[subdivision];
    if (!prepared) prepared = std::make_unique<RenderScene>(*scene, options);
    return *prepared;
  }
  mutable std::mutex scenes_mutex;
  mutable std::map<std::vector<int>, std::unique_ptr<RenderScene>> scenes;  // besides render_scene
};

PreviewSession::PreviewSession(PreviewSource source, PreviewSessionOptions options)
    : label_(std::move(source.label)),
      folder_(canonical_path(source.folder)),
      read_root_(options.read_root.empty() ? folder_ : canonical_path(fs::absolute(options.read_root))),
      save_name_(std::move(source.save_name)),
      options_(options) {
  if (!options.read_root.empty()) {
    std::error_code error;
    if (!fs::is_directory(read_root_, error))
      throw_input_error(request_part("--root"), "--root " + options.read_root.string() + " is not a folder");
    if (!path_inside_folder(folder_, read_root_))
      throw_input_error(request_part("--root"), "the scene's folder " + folder_.string() + " is not inside --root " +
                                                      read_root_.string());
  }
  // A scene that is wrong is reported against its own file's lines, not
  // against the server's rewrite of it (loading twice costs little: what is
  // prepared is kept in the session's cache).
  if (!source.file_text.empty()) load_snapshot(source.file_text, label_, false);
  snapshot_ = make_snapshot(source.document_text, label_, 1);
  generation_ = 1;
}

PreviewSession::~PreviewSession() = default;

std::shared_ptr<PreviewSession::Snapshot> PreviewSession::load_snapshot(const std::string& text,
                                                                        const std::string& label, bool printed) const {
  auto snapshot = std::make_shared<Snapshot>();
  snapshot->text = text;
  snapshot->base = JsonDocument::parse_text(text, label, folder_);
  if (printed) snapshot->base->omit_lines_from_locations();
  snapshot->base->confine_files_to(read_root_);
  // Exactly what `limner render` does for a still: the animation's first frame.
  const Animation animation = read_scene_animation(*snapshot->base, {}, &preparation_);
  SceneLoadOptions load;
  load.frame = double(animation.first_frame);
  load.cache = &preparation_;
  snapshot->scene =
      std::make_unique<SceneDesc>(load_scene_document(std::make_shared<JsonDocument>(*snapshot->base), {}, load));
  const RenderSettings& settings = snapshot->scene->render;
  snapshot->levels = preview_levels(settings.width, settings.height, settings.spp, options_.max_preview_size);
  // Each edit is a render of the session's cache: what it does not use may go beyond the budget.
  snapshot->cache = &preparation_;
  preparation_.begin_render();
  snapshot->render_scene = std::make_unique<RenderScene>(*snapshot->scene, snapshot->options_for(0));
  snapshot->sample_frame = animation.sample_frame(animation.first_frame);
  return snapshot;
}

std::shared_ptr<PreviewSession::Snapshot> PreviewSession::make_snapshot(const std::string& text,
                                                                        const std::string& label,
                                                                        uint64_t generation, bool printed) const {
  std::shared_ptr<Snapshot> snapshot = load_snapshot(text, label, printed);
  snapshot->generation = generation;

  OrderedJson views = OrderedJson::array();
  views.push_back({{"id", "color"}, {"label", "Colour (the render)"}});
  std::vector<std::vector<std::string>> layer_names;
  for (const Look* look : snapshot->render_scene->looks()) layer_names.push_back(look->layer_names());
  size_t layer_count = 0;
  for (const auto& names : layer_names) layer_count = std::max(layer_count, names.size());
  for (size_t k = 0; k < layer_count; ++k) {
    std::string label = "layer " + std::to_string(k) + " alone";
    std::string what;
    for (size_t l = 0; l < layer_names.size(); ++l)
      if (k < layer_names[l].size())
        what += (what.empty() ? "" : " | ") + snapshot->render_scene->looks()[l]->name() + ": " + layer_names[l][k];
    views.push_back({{"id", "layer:" + std::to_string(k)}, {"label", label + " — " + what}});
  }
  snapshot->layer_views = layer_count;
  std::vector<AovChannel> channels = builtin_aov_channels();
  for (const Look* look : snapshot->render_scene->looks())
    for (const AovChannel& channel : look->aov_channels()) channels.push_back(channel);
  for (const AovChannel& channel : channels) {
    if (snapshot->aovs.count(channel.name)) continue;
    snapshot->aovs.emplace(channel.name, channel);
    views.push_back({{"id", "aov:" + channel.name}, {"label", "AOV " + channel.name}});
  }
  snapshot->description = describe_snapshot(*snapshot, OrderedJson::parse(text), std::move(views));
  return snapshot;
}

std::shared_ptr<const PreviewSession::Snapshot> PreviewSession::current() const {
  const std::lock_guard<std::mutex> lock(state_mutex_);
  return snapshot_;
}

OrderedJson PreviewSession::update(const OrderedJson& document) {
  if (!document.is_object())
    throw_input_error(request_part("request"), "\"document\" must be a JSON object (a limner scene)");
  const uint64_t edit = ++edits_;
  // Loaded outside the lock: a slow load (new geometry) must not block previews of the current scene.
  std::shared_ptr<Snapshot> next;
  try {
    next = make_snapshot(pretty(with_editable_defaults(document)), label_ + " (as edited)", 0, /*printed=*/true);
  } catch (const nlohmann::json::exception& error) {
    // A reader that met a value of an unexpected type before checking it.
    throw_input_error(request_part("document"), std::string("the scene has a value of the wrong type: ") + error.what());
  }
  {
    const std::lock_guard<std::mutex> lock(state_mutex_);
    if (edit < newest_edit_applied_) throw StalePreview();  // a newer edit loaded first
    newest_edit_applied_ = edit;
    next->generation = generation_.load() + 1;
    snapshot_ = next;
    cache_.clear();
    generation_ = next->generation;  // from here on older renders see that they are stale
  }
  return describe();
}

OrderedJson PreviewSession::describe_snapshot(const Snapshot& snapshot, OrderedJson document, OrderedJson views) const {
  const SceneDesc& scene = *snapshot.scene;
  OrderedJson result;
  result["generation"] = 0;  // set by describe(); first, as the page reads it
  result["document"] = std::move(document);
  result["source"] = label_;
  result["save_path"] = save_name_;

  const CameraDesc& camera = scene.camera;
  Vec3f position = camera.position, look_at = camera.look_at, up = camera.up;
  if (camera.camera_to_world) {
    const Mat4f& world = *camera.camera_to_world;
    position = world.block<3, 1>(0, 3);
    up = world.block<3, 1>(0, 1).normalized();
    const float distance = std::max(1e-3f, 2.0f * snapshot.render_scene->scene_scale());
    look_at = position - world.block<3, 1>(0, 2).normalized() * distance;
  }
  result["camera"] = {{"type", camera.type == CameraType::Orthographic ? "orthographic" : "perspective"},
                      {"position", vector_json(position)},
                      {"look_at", vector_json(look_at)},
                      {"up", vector_json(up)},
                      {"fov", shortest(camera.fov_degrees)},
                      {"ortho_height", shortest(camera.ortho_height)}};
  result["render_size"] = {{"width", scene.render.width}, {"height", scene.render.height}, {"spp", scene.render.spp}};
  OrderedJson levels = OrderedJson::array();
  for (const PreviewLevel& level : snapshot.levels)
    levels.push_back({{"width", level.width}, {"height", level.height}, {"spp", level.spp}});
  result["levels"] = levels;
  result["views"] = std::move(views);
  result["schema"] = OrderedJson::parse(build_parameter_schema(snapshot.base, &preparation_).dump());

  PaintLibrary library;
  if (scene.paints) library.add_scene_paints(*scene.paints);
  OrderedJson paints = OrderedJson::array();
  for (const std::string& name : library.names()) {
    const Paint* paint = library.find(name);
    if (!paint) continue;
    const KmLayer layer = km_layer(paint->K, paint->S, 1.0f);
    paints.push_back({{"name", name},
                      {"over_white", format_hex_color(km_over_paper(layer, Rgb::Ones()))},
                      {"over_black", format_hex_color(km_over_paper(layer, Rgb::Zero()))},
                      {"builtin", find_builtin_paint(name) != nullptr}});
  }
  result["paints"] = paints;
  return result;
}

OrderedJson PreviewSession::describe() const {
  const std::shared_ptr<const Snapshot> snapshot = current();
  OrderedJson result = snapshot->description;
  result["generation"] = snapshot->generation;
  return result;
}

PreviewImage PreviewSession::render(uint64_t generation, int level, const std::string& view) {
  const std::shared_ptr<const Snapshot> snapshot = current();
  if (generation > snapshot->generation)
    throw_input_error(request_part("generation"), "generation " + std::to_string(generation) +
                                                      " does not exist; the current one is " +
                                                      std::to_string(snapshot->generation));
  if (snapshot->generation != generation) throw StalePreview();
  if (level < 0 || size_t(level) >= snapshot->levels.size())
    throw_input_error(request_part("level"), "level must be between 0 and " +
                                                   std::to_string(snapshot->levels.size() - 1) + ", got " +
                                                   std::to_string(level));
  RenderOptions options;
  const AovChannel* aov = nullptr;
  if (view.rfind("layer:", 0) == 0) {
    const std::string index = view.substr(6);
    if (index.empty() || index.size() > 3 || !std::all_of(index.begin(), index.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
        size_t(std::stoi(index)) >= snapshot->layer_views)
      throw_input_error(request_part("view"), "no paint layer '" + index + "' (the scene's looks have " +
                                                    std::to_string(snapshot->layer_views) + " layers)");
    options.solo_layer = std::stoi(index);
  } else if (view.rfind("aov:", 0) == 0) {
    const auto found = snapshot->aovs.find(view.substr(4));
    if (found == snapshot->aovs.end()) throw_input_error(request_part("view"), "no AOV '" + view.substr(4) + "'");
    aov = &found->second;
    options.aovs = {aov->name};
  } else if (view != "color") {
    throw_input_error(request_part("view"), "view must be \"color\", \"layer:K\" or \"aov:NAME\", got \"" + view + "\"");
  }

  {
    const std::lock_guard<std::mutex> lock(state_mutex_);
    for (const CachedImage& cached : cache_)
      if (cached.generation == generation && cached.level == level && cached.view == view)
        return PreviewImage{cached.png, generation, level, 0.0};
  }

  // The page asks for one image at a time, so a newer request means the
  // older one is no longer wanted (another view, another level): it stops too.
  const uint64_t request = ++requests_;
  auto superseded = [this, generation, request] {
    return stopped_.load() || generation_.load() != generation || requests_.load() != request;
  };
  // Prepared outside the render lock: a newer edit's first image need not wait for it.
  const RenderScene& render_scene = snapshot->scene_for(size_t(level));
  const std::lock_guard<std::mutex> render_lock(render_mutex_);
  if (superseded()) throw StalePreview();
  const auto start = std::chrono::steady_clock::now();
  const PreviewLevel& size = snapshot->levels[size_t(level)];
  options.threads = options_.threads;
  options.frame = snapshot->sample_frame;
  options.width = size.width;
  options.height = size.height;
  options.spp = size.spp;
  options.cancelled = superseded;
  ImageBuffer image;
  try {
    image = render_image(render_scene, options);
  } catch (const RenderCancelled&) {
    throw StalePreview();
  }
  if (aov) image = aov_display_image(image, *aov);

  // The same encoder (and so the same 8-bit pixels) as `limner render -o NAME.png`,
  // in memory: a preview needs no file, nor its flush to the disk.
  WriteOptions write_options;
  write_options.background = snapshot->scene->render.background;
  const std::vector<unsigned char> png = encode_image(ImageFormat::Png, image, write_options);
  PreviewImage result{std::string(png.begin(), png.end()), generation, level, 0.0};
  result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  const std::lock_guard<std::mutex> lock(state_mutex_);
  if (generation_.load() == generation) {
    cache_.push_front(CachedImage{generation, level, view, result.png});
    if (cache_.size() > kCachedImages) cache_.pop_back();
  }
  return result;
}

SaveResult PreviewSession::save(const std::string& path, bool overwrite) {
  using Reason = SaveRefused::Reason;
  if (path.empty() || path.find('\0') != std::string::npos)
    throw SaveRefused(Reason::Forbidden, "give a file name ending in .json");
  std::error_code error;
  const fs::path target = fs::weakly_canonical(folder_ / fs::path(path), error);
  if (error) throw SaveRefused(Reason::Forbidden, "cannot resolve '" + path + "': " + error.message());
  if (!path_inside_folder(target, folder_))
    throw SaveRefused(Reason::Forbidden, "'" + path + "' is outside the scene's folder " + folder_.string());
  // The scene's own folder only: its relative paths (meshes, imports, brushes) stay right.
  if (target.parent_path() != folder_)
    throw SaveRefused(Reason::Forbidden, "'" + path + "' is in a sub-folder; a scene is saved beside the one it came "
                                         "from (in " + folder_.string() + ") so that its relative paths stay right");
  if (target.extension() != ".json")
    throw SaveRefused(Reason::Forbidden, "a scene is saved as a .json file, got '" + path + "'");
  const fs::file_status status = fs::symlink_status(target, error);
  if (fs::is_symlink(status)) throw SaveRefused(Reason::Forbidden, "'" + path + "' is a symbolic link");
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw SaveRefused(Reason::Forbidden, "'" + path + "' is not a regular file");

  const std::lock_guard<std::mutex> save_lock(save_mutex_);  // one save at a time: the exists check holds
  const std::shared_ptr<const Snapshot> snapshot = current();
  SaveResult result;
  result.path = target.lexically_relative(folder_).generic_string();
  if (fs::exists(fs::symlink_status(target, error))) {
    if (!overwrite) throw SaveRefused(Reason::Exists, "'" + result.path + "' exists; ask to overwrite it (a backup is kept)");
    fs::path backup = target;
    backup += ".bak";
    for (int n = 1; fs::exists(fs::symlink_status(backup, error)); ++n) {
      backup = target;
      backup += ".bak." + std::to_string(n);
    }
    fs::copy_file(target, backup, error);
    if (error) throw_render_error("cannot back up '" + result.path + "' before overwriting it: " + error.message());
    result.backup = backup.lexically_relative(folder_).generic_string();
  }
  AtomicOutputPath output(target);
  {
    std::ofstream out(output.temporary(), std::ios::binary);
    out << snapshot->text;
    out.close();
    if (!out) throw_render_error("cannot write '" + output.temporary().string() + "'");
  }
  output.commit();
  result.bytes = snapshot->text.size();
  return result;
}

}  // namespace limner
