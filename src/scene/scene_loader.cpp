#include "scene/scene_loader.h"

#include "core/parameter_recorder.h"

#include "core/file_confinement.h"
#include "core/regular_file.h"
#include "geometry/subdivision_budget.h"

#include "scene/animation.h"
#include "scene/builtin_meshes.h"
#include "scene/importer.h"
#include "scene/style_assignment.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <mutex>

namespace limner {

namespace {

namespace fs = std::filesystem;

bool is_gltf(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  return extension == ".gltf" || extension == ".glb";
}

bool is_json(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  return extension == ".json";
}

Mat4f rotation_xyz_degrees(const Vec3f& degrees_xyz) {
  // Blender's "XYZ Euler": rotate about X first, then Y, then Z.
  const Eigen::AngleAxisf rx(radians(degrees_xyz.x()), Vec3f::UnitX());
  const Eigen::AngleAxisf ry(radians(degrees_xyz.y()), Vec3f::UnitY());
  const Eigen::AngleAxisf rz(radians(degrees_xyz.z()), Vec3f::UnitZ());
  Mat4f m = Mat4f::Identity();
  m.topLeftCorner<3, 3>() = (rz * ry * rx).toRotationMatrix();
  return m;
}

Mat4f read_transform(const Parameters& object) {
  object.accept("transform");
  if (!object.has("transform")) return Mat4f::Identity();
  const Json& value = object.get_json("transform");
  const SourceLocation where = object.location("transform");
  if (value.is_array()) {
    // A 4×4 matrix written as four rows.
    Mat4f m;
    bool well_formed = value.size() == 4;
    for (int row = 0; well_formed && row < 4; ++row) {
      const Json& row_value = value[row];
      well_formed = row_value.is_array() && row_value.size() == 4;
      for (int column = 0; well_formed && column < 4; ++column) {
        well_formed = row_value[column].is_number();
        if (well_formed) m(row, column) = row_value[column].get<float>();
      }
    }
    if (!well_formed) throw_input_error(where, "transform must be an object {translate, rotate, scale} or a 4×4 matrix given as 4 rows of 4 numbers");
    if (!m.allFinite() || std::abs(m.topLeftCorner<3, 3>().determinant()) < 1e-12f)
      throw_input_error(where, "transform matrix is singular or not finite");
    return m;
  }
  const Parameters transform = object.child("transform");
  const Vec3f translate = transform.get_vec3("translate", Vec3f::Zero());
  const Vec3f rotate = transform.get_vec3("rotate", Vec3f::Zero());
  Vec3f scale = Vec3f::Ones();
  transform.accept("scale");
  if (transform.has("scale")) {
    if (transform.get_json("scale").is_number())
      scale = Vec3f::Constant(transform.get_float("scale", 1.0f));
    else
      scale = transform.get_vec3("scale", scale);
    if ((scale.array() == 0.0f).any()) transform.fail("scale", "scale must not be zero on any axis");
  }
  transform.finish();
  Mat4f m = Mat4f::Identity();
  m.block<3, 1>(0, 3) = translate;
  Mat4f s = Mat4f::Identity();
  s.diagonal().head<3>() = scale;
  return m * rotation_xyz_degrees(rotate) * s;
}

// render.paper: a colour, or {color, grain: {size | size_mm + dpi, seed, octaves, image}, relief: {…}}.
void read_paper(const Parameters& render_params, RenderSettings& render) {
  render.paper_sheet.where = render_params.location("paper");
  const Json& render_object = render_params.object();
  const auto paper = render_object.find("paper");
  if (paper == render_object.end() || !paper->is_object()) {
    render.paper = render_params.get_color("paper", render.paper);
    return;
  }
  const Parameters p = render_params.child("paper");
  PaperDesc& sheet = render.paper_sheet;
  render.paper = p.get_color("color", render.paper);
  if (const std::optional<Parameters> grain = p.optional_child("grain")) {
    grain->accept("size_mm");
    if (grain->has("size_mm")) {
      // A size on the printed sheet: millimetres at the print resolution.
      if (grain->has("size")) grain->fail("size", "give the grain size in pixels (size) or in millimetres (size_mm), not both");
      const float millimetres = grain->get_float("size_mm", 0.25f, 1e-3f, 1000.0f);
      const float dpi = grain->get_float("dpi", 300.0f, 1.0f, 10000.0f);
      sheet.grain_size = millimetres / 25.4f * dpi;
    } else {
      sheet.grain_size = grain->get_float("size", sheet.grain_size, 0.25f, 4096.0f);
      grain->accept("dpi");
      if (grain->has("dpi")) grain->fail("dpi", "dpi applies to size_mm, the grain size on the printed sheet");
    }
    sheet.grain_seed = uint32_t(grain->get_number("seed", sheet.grain_seed, 0.0, 4294967295.0));
    sheet.grain_octaves = grain->get_int("octaves", sheet.grain_octaves, 1, 8);
    grain->accept("image");
    if (grain->has("image")) {
      const std::string image = grain->get_string("image", "");
      sheet.grain_image = grain->document()->resolve_file(image, grain->location("image")).string();
    }
    grain->finish();
  }
  if (const std::optional<Parameters> relief = p.optional_child("relief")) {
    sheet.relief = relief->get_float("strength", sheet.relief, 0.0f, 4.0f);
    sheet.light_azimuth_degrees = relief->get_float("azimuth", sheet.light_azimuth_degrees, -360.0f, 360.0f);
    sheet.light_elevation_degrees = relief->get_float("elevation", sheet.light_elevation_degrees, 1.0f, 90.0f);
    relief->finish();
  }
  p.finish();
}

void read_render_settings(const Parameters& root, RenderSettings& render) {
  if (!root.has("render")) return;
  const Parameters p = root.child("render");
  render.width = p.get_int("width", render.width, 1, 16384);
  render.height = p.get_int("height", render.height, 1, 16384);
  render.spp = p.get_int("spp", render.spp, 1, 65536);
  render.seed = uint64_t(p.get_int("seed", int(render.seed), 0));
  read_paper(p, render);
  render.background = p.get_color("background", render.paper);
  if (p.has("background_alpha"))
    render.background_alpha = p.get_float("background_alpha", 1.0f, 0.0f, 1.0f);
  else  // its default depends on the looks in use (scene_desc.h)
    record_parameter(p, "background_alpha", "number", Json(), 0.0, 1.0);
  render.effects = p.get_bool("effects", render.effects);
  const std::string filter = p.get_choice("filter", "tent", {"tent", "box"});
  render.filter = filter == "box" ? PixelFilter::Box : PixelFilter::Tent;
  render.filter_radius = p.get_float("filter_radius", render.filter == PixelFilter::Box ? 0.5f : 1.0f, 0.05f, 4.0f);
  p.finish();
}

CameraDesc read_camera(const Parameters& p) {
  CameraDesc camera;
  camera.where = p.location();
  const std::string type = p.get_choice("type", "perspective", {"perspective", "orthographic"});
  camera.type = type == "orthographic" ? CameraType::Orthographic : CameraType::Perspective;
  camera.fov_degrees = p.get_float("fov", camera.fov_degrees, 0.01f, 179.0f);
  camera.ortho_height = p.get_float("height", camera.ortho_height, 1e-6f);
  camera.position = p.get_vec3("position", camera.position);
  camera.look_at = p.get_vec3("look_at", camera.look_at);
  camera.up = p.get_vec3("up", camera.up);
  camera.name = p.get_string("name", "");
  // In double: the difference of two floats near ±3.4e38 overflows a float.
  const Eigen::Vector3d forward = camera.look_at.cast<double>() - camera.position.cast<double>();
  if (forward.norm() < 1e-9) p.fail("look_at", "camera look_at must differ from its position");
  if (camera.up.norm() < 1e-9f || forward.normalized().cross(camera.up.cast<double>().normalized()).norm() < 1e-6)
    p.fail("up", "camera up must not be zero or parallel to the viewing direction");
  p.finish();
  return camera;
}

LightDesc read_light(const Parameters& p) {
  LightDesc light;
  light.where = p.location();
  const std::string type = p.get_choice("type", "directional", {"directional", "point", "spot", "ambient"});
  light.type = type == "point" ? LightType::Point
               : type == "spot" ? LightType::Spot
               : type == "ambient" ? LightType::Ambient
                                   : LightType::Directional;
  light.name = p.get_string("name", "");
  light.color = p.get_color("color", light.color);
  light.intensity = p.get_float("intensity", light.intensity, 0.0f);
  light.cast_shadows = p.get_bool("shadows", light.cast_shadows);
  if (light.type == LightType::Directional || light.type == LightType::Spot) {
    const Vec3f direction = p.get_vec3("direction", light.direction);
    if (direction.norm() < 1e-9f) p.fail("direction", "light direction must not be zero");
    light.direction = direction.normalized();
  }
  if (light.type == LightType::Point || light.type == LightType::Spot) light.position = p.get_vec3("position", light.position);
  if (light.type == LightType::Spot) {
    light.outer_cone_degrees = p.get_float("outer_cone", light.outer_cone_degrees, 0.0f, 90.0f);
    light.inner_cone_degrees = p.get_float("inner_cone", std::min(light.inner_cone_degrees, light.outer_cone_degrees), 0.0f,
                                           light.outer_cone_degrees);
  }
  p.finish();
  return light;
}

// Mesh and glTF files are imported once per process and shared by every
// scene loaded from then on (each frame of an animation, each re-render), so
// their meshes keep their identity and everything prepared from them stays
// cached. A file is imported again when its modification time or size
// changes; the kImportCacheCapacity most recently used files are kept.
constexpr size_t kImportCacheCapacity = 32;

class ImportCache {
 public:
  std::shared_ptr<const ImportedScene> get(const fs::path& file, const SourceLocation& where) {
    std::error_code error;
    const fs::path absolute = fs::absolute(file, error).lexically_normal();
    const std::string key = (error ? file : absolute).string();
    Stamp stamp;
    stamp.time = fs::last_write_time(file, error);
    stamp.size = error ? 0 : fs::file_size(file, error);
    std::unique_lock lock(mutex_);
    for (auto entry = entries_.begin(); entry != entries_.end(); ++entry) {
      if (entry->key != key) continue;
      if (entry->stamp == stamp) {
        entries_.splice(entries_.begin(), entries_, entry);  // most recently used first
        return entry->scene;
      }
      entries_.erase(entry);
      break;
    }
    lock.unlock();
    // Imported outside the lock: a large file must not hold up other loads.
    auto scene = std::make_shared<const ImportedScene>(import_file(file, where));
    lock.lock();
    entries_.push_front(Entry{key, stamp, scene});
    while (entries_.size() > kImportCacheCapacity) entries_.pop_back();
    return scene;
  }

 private:
  struct Stamp {
    fs::file_time_type time{};
    uintmax_t size = 0;
    bool operator==(const Stamp&) const = default;
  };
  struct Entry {
    std::string key;
    Stamp stamp;
    std::shared_ptr<const ImportedScene> scene;
  };
  std::mutex mutex_;
  std::list<Entry> entries_;
};

ImportCache& import_cache() {
  static ImportCache cache;
  return cache;
}

// The files of one scene at one moment of its animation.
class MeshFileCache {
 public:
  explicit MeshFileCache(double seconds) : seconds_(seconds) {}
  const ImportedScene& get(const fs::path& file, const SourceLocation& where) {
    auto found = files_.find(file.string());
    if (found == files_.end()) {
      const std::shared_ptr<const ImportedScene> imported = import_cache().get(file, where);
      found = files_.emplace(file.string(), imported->animation ? imported_scene_at(*imported, seconds_) : *imported).first;
    }
    return found->second;
  }

 private:
  double seconds_;
  std::map<std::string, ImportedScene> files_;
};

void read_objects(const Parameters& root, const JsonDocument& document, MeshFileCache& files, std::vector<ObjectDesc>& out) {
  if (!root.has("objects")) return;
  const std::vector<Parameters> objects = root.child_array("objects");
  for (size_t i = 0; i < objects.size(); ++i) {
    const Parameters& p = objects[i];
    const std::string mesh = p.require_string("mesh");
    const SourceLocation mesh_where = p.location("mesh");
    const std::string name = p.get_string("name", "");
    const Mat4f transform = read_transform(p);
    const std::string style = p.get_string("style", "");
    const int subdivision = p.get_int("subdivision", 0, 0, 6);
    p.finish();
    auto add = [&](std::shared_ptr<const TriangleMesh> triangles, const std::string& default_name, const Mat4f& local,
                   const std::string& source, std::shared_ptr<const Material> material) {
      ObjectDesc object;
      object.material = std::move(material);
      object.name = name.empty() ? default_name : name;
      check_subdivision_budget(triangles->triangles.size(), subdivision, "'" + object.name + "'", p.location("subdivision"));
      object.mesh = std::move(triangles);
      object.mesh_source = source;
      object.transform = transform * local;
      object.style = style;
      object.subdivision = subdivision;
      object.where = p.location();
      out.push_back(std::move(object));
    };
    if (mesh.rfind("builtin:", 0) == 0) {
      const std::string builtin = mesh.substr(8);
      add(builtin_mesh(builtin, mesh_where), builtin, Mat4f::Identity(), mesh, nullptr);
      continue;
    }
    const fs::path file = document.resolve_file(mesh, mesh_where);
    const ImportedScene& imported = files.get(file, mesh_where);
    if (imported.objects.empty()) throw_input_error(mesh_where, "mesh file '" + mesh + "' contains no triangle mesh");
    for (size_t k = 0; k < imported.objects.size(); ++k) {
      const ObjectDesc& piece = imported.objects[k];
      const std::string piece_name = imported.objects.size() == 1 ? fs::path(mesh).stem().string() : piece.name;
      add(piece.mesh, piece_name, piece.transform, piece.mesh_source.empty() ? mesh : piece.mesh_source, piece.material);
    }
  }
}

// One entry of `import`: a file path, or {"file", "style", "subdivision",
// "transform"} whose keys apply to every object of the file (the transform
// after the file's own node transforms; the file's cameras and lights stay).
struct ImportEntry {
  std::string file;
  std::string style;
  int subdivision = 0;
  Mat4f transform = Mat4f::Identity();
  SourceLocation where;
};

std::vector<ImportEntry> read_import_entries(const Parameters& root) {
  std::vector<ImportEntry> entries;
  if (!root.has("import")) return entries;
  const Json& value = root.get_json("import");
  auto read_entry = [&](const Json& element, const JsonPointer& pointer) {
    ImportEntry entry;
    entry.where = root.document()->locate(pointer);
    if (element.is_string()) {
      entry.file = element.get<std::string>();
    } else if (element.is_object()) {
      const Parameters p(root.document(), pointer);
      entry.file = p.require_string("file");
      entry.where = p.location("file");
      entry.style = p.get_string("style", "");
      entry.subdivision = p.get_int("subdivision", 0, 0, 6);
      entry.transform = read_transform(p);
      p.finish();
    } else {
      throw_input_error(entry.where, "an import is a file path or {\"file\": path, \"style\", \"subdivision\", \"transform\"}");
    }
    entries.push_back(std::move(entry));
  };
  const JsonPointer pointer = root.pointer() / "import";
  if (value.is_array()) {
    for (size_t i = 0; i < value.size(); ++i) read_entry(value[i], pointer / i);
  } else if (value.is_string() || value.is_object()) {
    read_entry(value, pointer);
  } else {
    root.fail("import", "import must be a file path, an {\"file\": …} object, or an array of them");
  }
  return entries;
}

// The files `import` names, from the raw document (the animation's range needs them before the scene is read).
std::vector<std::string> import_files(const Json& root) {
  std::vector<std::string> files;
  if (!root.is_object() || !root.contains("import")) return files;
  auto add = [&](const Json& element) {
    if (element.is_string()) files.push_back(element.get<std::string>());
    else if (element.is_object() && element.contains("file") && element["file"].is_string())
      files.push_back(element["file"].get<std::string>());
  };
  const Json& value = root["import"];
  if (value.is_array())
    for (const Json& element : value) add(element);
  else
    add(value);
  return files;
}

void read_styles(const Parameters& root, SceneDesc& scene) {
  if (!root.has("styles")) return;
  const Parameters styles = root.child("styles");
  for (const std::string& name : styles.keys()) {
    StyleDesc style;
    style.name = name;
    style.params = styles.child(name);
    style.look = style.params.require_string("look");
    scene.styles.push_back(std::move(style));
  }
  styles.finish();
}

}  // namespace

Json default_lights_json() {
  return Json::parse(R"([
    {"type": "directional", "name": "default key", "direction": [0.45, -0.75, -0.5], "color": [1, 0.95, 0.88]},
    {"type": "ambient", "name": "default ambient", "color": [0.8, 0.85, 1], "intensity": 0.2}
  ])");
}

std::vector<LightDesc> default_lights() {
  // Read from their JSON, so a scene that writes them out gets exactly these;
  // not recorded, as they are no key of the scene being read.
  ParameterRecorder not_the_scene;
  const ScopedParameterRecording not_recorded(not_the_scene);
  const auto document = JsonDocument::from_json(Json::object({{"lights", default_lights_json()}}), "default lights");
  std::vector<LightDesc> lights;
  for (const Parameters& light : Parameters(document, JsonPointer()).child_array("lights")) lights.push_back(read_light(light));
  return lights;
}

CameraDesc frame_objects(const std::vector<ObjectDesc>& objects, float fov_degrees, float aspect) {
  Vec3f lower = Vec3f::Constant(std::numeric_limits<float>::infinity()), upper = -lower;
  for (const ObjectDesc& object : objects) {
    for (const Vec3f& p : object.mesh->positions) {
      const Vec3f world = transform_point(object.transform, p);
      lower = lower.cwiseMin(world);
      upper = upper.cwiseMax(world);
    }
  }
  CameraDesc camera;
  camera.fov_degrees = fov_degrees;
  if (objects.empty()) return camera;
  const Vec3f center = 0.5f * (lower + upper);
  const float radius = std::max(1e-6f, 0.5f * (upper - lower).norm());
  // Fit the bounding sphere in the narrower of the two fields of view.
  const float half_vertical = radians(fov_degrees) * 0.5f;
  const float half_narrowest = aspect >= 1.0f ? half_vertical : std::atan(std::tan(half_vertical) * aspect);
  const float distance = radius / std::sin(half_narrowest) * 1.05f;
  const Vec3f view_direction = Vec3f(0.55f, 0.4f, 1.0f).normalized();
  camera.look_at = center;
  camera.position = center + view_direction * distance;
  camera.name = "automatic framing";
  return camera;
}

SceneDesc load_scene_document(std::shared_ptr<JsonDocument> document, const std::vector<std::string>& overrides,
                              std::optional<double> frame) {
  // The importers check the files they open themselves (glTF buffers, OBJ materials) against this.
  const ScopedFileConfinement confinement(document->confined_folder());
  // An empty `render` object lets --set render.width=… work on any scene.
  if (document->root().is_object() && !document->root().contains("render")) document->root()["render"] = Json::object();
  for (const std::string& assignment : overrides) apply_override(*document, assignment);
  if (!document->root().is_object())
    throw_input_error(document->locate(JsonPointer()), "a scene file must hold a JSON object");
  // The animation is evaluated after --set (which may edit it), and --set is
  // applied again afterwards, so a value given on the command line wins over a track.
  const Animation animation = read_animation(document);
  const double at_frame = frame.value_or(double(animation.first_frame));
  if (!animation.tracks.empty()) {
    apply_animation(*document, animation, at_frame);
    for (const std::string& assignment : overrides) apply_override(*document, assignment);
  }

  SceneDesc scene;
  scene.document = document;
  scene.source = document->file_label();
  const Parameters root(document, JsonPointer());
  // Optional top-level blocks are known keys even when absent, for "did you mean".
  for (const char* key : {"render", "camera", "lights", "objects", "styles", "paints", "import", "assign", "animation"})
    root.accept(key);
  read_render_settings(root, scene.render);

  // glTF time 0 is frame 1, as Blender exports it.
  MeshFileCache files((at_frame - 1.0) / animation.fps);
  std::vector<CameraDesc> imported_cameras;
  for (const ImportEntry& entry : read_import_entries(root)) {
    const fs::path file = document->resolve_file(entry.file, entry.where);
    const ImportedScene& imported = files.get(file, entry.where);
    for (ObjectDesc object : imported.objects) {
      object.transform = entry.transform * object.transform;
      object.style = entry.style;
      object.subdivision = entry.subdivision;
      scene.objects.push_back(std::move(object));
    }
    imported_cameras.insert(imported_cameras.end(), imported.cameras.begin(), imported.cameras.end());
    scene.lights.insert(scene.lights.end(), imported.lights.begin(), imported.lights.end());
  }
  read_objects(root, *document, files, scene.objects);
  if (scene.objects.empty()) throw_input_error(document->locate(JsonPointer()), "the scene has no objects to render");

  if (root.has("lights")) {
    for (const Parameters& light : root.child_array("lights")) scene.lights.push_back(read_light(light));
  }
  if (scene.lights.empty()) scene.lights = default_lights();

  read_styles(root, scene);
  assign_styles(root, scene, &read_transform);
  scene.paints = root.optional_child("paints");

  const bool size_given = root.has("render") && (root.child("render").has("width") || root.child("render").has("height"));
  if (root.has("camera")) {
    scene.camera = read_camera(root.child("camera"));
  } else if (!imported_cameras.empty()) {
    scene.camera = imported_cameras.front();
    // A glTF camera carries the aspect ratio it was framed for (Blender's
    // render size); keep it so the framing is exactly the exporter's.
    if (scene.camera.aspect_ratio && !size_given)
      scene.render.height = std::max(1, int(std::lround(float(scene.render.width) / *scene.camera.aspect_ratio)));
  } else {
    scene.camera = frame_objects(scene.objects, 40.0f, float(scene.render.width) / float(scene.render.height));
  }
  root.accept("animation");  // read by read_animation above
  root.finish();
  return scene;
}

std::shared_ptr<JsonDocument> read_scene_document(const fs::path& file) {
  const SourceLocation where{file.string()};
  require_regular_file(file, where, "scene");
  if (is_json(file)) return JsonDocument::parse_file(file);
  // A glTF or mesh file: a scene of just that file, framed automatically when it has no camera.
  Json scene = Json::object();
  scene["render"] = Json::object();
  if (is_gltf(file)) {
    scene["import"] = fs::absolute(file).string();
  } else {
    scene["objects"] = Json::array({Json{{"mesh", fs::absolute(file).string()}}});
  }
  return JsonDocument::from_json(scene, file.string(), fs::absolute(file).parent_path());
}

std::shared_ptr<JsonDocument> demo_scene_document() {
  return JsonDocument::parse_text(demo_scene_json(), "builtin:demo");
}

SceneDesc load_scene_file(const fs::path& file, const std::vector<std::string>& overrides) {
  return load_scene_document(read_scene_document(file), overrides);
}

SceneDesc load_demo_scene(const std::vector<std::string>& overrides) {
  return load_scene_document(demo_scene_document(), overrides);
}

Animation read_scene_animation(const JsonDocument& base, const std::vector<std::string>& overrides) {
  const ScopedFileConfinement confinement(base.confined_folder());
  auto document = std::make_shared<JsonDocument>(base);
  if (document->root().is_object() && !document->root().contains("render")) document->root()["render"] = Json::object();
  for (const std::string& assignment : overrides) apply_override(*document, assignment);
  Animation animation = read_animation(document);
  const Json& root = document->root();
  if (animation.declared && root["animation"].contains("frames")) return animation;
  // No frame range of its own: that of the longest imported glTF animation.
  const std::vector<std::string> imports = import_files(root);
  double duration = 0.0;
  for (const std::string& path : imports) {
    const fs::path file = document->resolve_file(path, document->locate(JsonPointer("/import")));
    std::error_code error;
    if (!is_gltf(file) || !fs::exists(file, error)) continue;  // the scene load reports it
    const std::shared_ptr<const ImportedScene> imported =
        import_cache().get(file, document->locate(JsonPointer("/import")));
    if (imported->animation) duration = std::max(duration, imported->animation->duration());
  }
  if (duration > 0.0) animation.last_frame = animation.first_frame + int(std::lround(duration * animation.fps));
  return animation;
}

}  // namespace limner
