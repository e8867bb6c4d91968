#include "scene/scene_loader.h"


#include "core/file_confinement.h"
#include "core/regular_file.h"
#include "geometry/mesh_content.h"
#include "geometry/subdivision_budget.h"

#include "scene/animation.h"
#include "scene/builtin_meshes.h"
#include "scene/importer.h"
#include "scene/scene_parameters.h"
#include "scene/style_assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
        if (!well_formed) break;
        // Checked as a double: converting one beyond the float range is undefined behaviour.
        const double entry = row_value[column].get<double>();
        if (!(std::abs(entry) <= double(std::numeric_limits<float>::max())))
          throw_input_error(where, "transform matrix entry [" + std::to_string(row) + "][" + std::to_string(column) +
                                       "] is beyond the 32-bit float range (±3.4e38)");
        m(row, column) = float(entry);
      }
    }
    if (!well_formed) throw_input_error(where, "transform must be an object {translate, rotate, scale} or a 4×4 matrix given as 4 rows of 4 numbers");
    if (!m.allFinite() || std::abs(m.topLeftCorner<3, 3>().determinant()) < 1e-12f)
      throw_input_error(where, "transform matrix is singular or not finite");
    return m;
  }
  const Parameters transform = object.child("transform");
  const ParameterTable& keys = transform_parameter_table();
  const Vec3f translate = read_vec3(transform, keys["translate"]);
  const Vec3f rotate = read_vec3(transform, keys["rotate"]);
  Vec3f scale = Vec3f::Ones();
  transform.accept("scale");
  if (transform.has("scale")) {
    if (transform.get_json("scale").is_number())
      scale = Vec3f::Constant(read_float(transform, keys["scale"]));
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
    render.paper = read_color(render_params, render_parameter_table()["paper"]);
    return;
  }
  const Parameters p = render_params.child("paper");
  PaperDesc& sheet = render.paper_sheet;
  render.paper = read_color(p, paper_parameter_table()["color"]);
  if (const std::optional<Parameters> grain = p.optional_child("grain")) {
    const ParameterTable& keys = paper_grain_parameter_table();
    grain->accept("size_mm");
    if (grain->has("size_mm")) {
      // A size on the printed sheet: millimetres at the print resolution.
      if (grain->has("size")) grain->fail("size", "give the grain size in pixels (size) or in millimetres (size_mm), not both");
      const float millimetres = read_float(*grain, keys["size_mm"]);
      const float dpi = read_float(*grain, keys["dpi"]);
      sheet.grain_size = millimetres / 25.4f * dpi;
    } else {
      sheet.grain_size = read_float(*grain, keys["size"]);
      grain->accept("dpi");
      if (grain->has("dpi")) grain->fail("dpi", "dpi applies to size_mm, the grain size on the printed sheet");
    }
    sheet.grain_seed = uint32_t(read_number(*grain, keys["seed"]));
    sheet.grain_octaves = read_int(*grain, keys["octaves"]);
    grain->accept("image");
    if (grain->has("image")) {
      const std::string image = grain->get_string("image", "");
      sheet.grain_image = grain->document()->resolve_file(image, grain->location("image")).string();
    }
    grain->finish();
  }
  if (const std::optional<Parameters> relief = p.optional_child("relief")) {
    const ParameterTable& keys = paper_relief_parameter_table();
    sheet.relief = read_float(*relief, keys["strength"]);
    sheet.light_azimuth_degrees = read_float(*relief, keys["azimuth"]);
    sheet.light_elevation_degrees = read_float(*relief, keys["elevation"]);
    relief->finish();
  }
  p.finish();
}

void read_render_settings(const Parameters& root, RenderSettings& render) {
  if (!root.has("render")) return;
  const Parameters p = root.child("render");
  const ParameterTable& keys = render_parameter_table();
  render.width = read_int(p, keys["width"]);
  render.height = read_int(p, keys["height"]);
  render.spp = read_int(p, keys["spp"]);
  render.seed = uint64_t(read_int(p, keys["seed"]));
  read_paper(p, render);
  render.background = read_color(p, keys["background"], render.paper);
  p.accept("background_alpha");  // absent, its default depends on the looks in use (scene_desc.h)
  if (p.has("background_alpha")) render.background_alpha = read_float(p, keys["background_alpha"], 1.0f);
  render.effects = read_bool(p, keys["effects"]);
  const std::string filter = read_choice(p, keys["filter"]);
  render.filter = filter == "box" ? PixelFilter::Box : PixelFilter::Tent;
  render.filter_radius = read_float(p, keys["filter_radius"], {{"filter", filter}});
  render.adaptive = read_bool(p, keys["adaptive"]);
  render.adaptive_threshold = read_float(p, keys["adaptive_threshold"]);
  render.dicing_rate = read_float(p, keys["dicing_rate"]);
  p.finish();
}

CameraDesc read_camera(const Parameters& p) {
  CameraDesc camera;
  camera.where = p.location();
  const ParameterTable& keys = camera_parameter_table();
  const std::string type = read_choice(p, keys["type"]);
  camera.type = type == "orthographic" ? CameraType::Orthographic : CameraType::Perspective;
  camera.fov_degrees = read_float(p, keys["fov"]);
  camera.ortho_height = read_float(p, keys["height"]);
  camera.position = read_vec3(p, keys["position"]);
  camera.look_at = read_vec3(p, keys["look_at"]);
  camera.up = read_vec3(p, keys["up"]);
  camera.name = read_string(p, keys["name"]);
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
  const ParameterTable& keys = light_parameter_table();
  const std::string type = read_choice(p, keys["type"]);
  light.type = type == "point" ? LightType::Point
               : type == "spot" ? LightType::Spot
               : type == "ambient" ? LightType::Ambient
                                   : LightType::Directional;
  light.name = read_string(p, keys["name"]);
  light.color = read_color(p, keys["color"]);
  light.intensity = read_float(p, keys["intensity"]);
  light.cast_shadows = read_bool(p, keys["shadows"]);
  if (light.type == LightType::Directional || light.type == LightType::Spot) {
    const Vec3f direction = read_vec3(p, keys["direction"]);
    if (direction.norm() < 1e-9f) p.fail("direction", "light direction must not be zero");
    light.direction = direction.normalized();
  }
  if (light.type == LightType::Point || light.type == LightType::Spot) light.position = read_vec3(p, keys["position"]);
  if (light.type == LightType::Spot) {
    light.outer_cone_degrees = read_float(p, keys["outer_cone"]);
    // Its range ends at outer_cone, not at the declared 90.
    light.inner_cone_degrees = read_float(p, keys["inner_cone"], std::min(light.inner_cone_degrees, light.outer_cone_degrees),
                                          light.outer_cone_degrees);
  }
  p.finish();
  return light;
}

// A mesh or glTF file imported, from `cache` (kind "import", keyed by its
// absolute path, size and modification time: a changed file is imported
// again) or now. Every frame of an animation and every edit of a preview
// finds its files imported.
std::shared_ptr<const ImportedScene> imported_file(PreparationCache& cache, const fs::path& file,
                                                   const SourceLocation& where) {
  std::error_code error;
  const fs::path absolute = fs::absolute(file, error).lexically_normal();
  const std::string path = (error ? file : absolute).string();
  const fs::file_time_type time = fs::last_write_time(file, error);
  const uintmax_t size = error ? 0 : fs::file_size(file, error);
  const ContentKey key =
      ContentHasher().add(std::string_view(path)).add(uint64_t(time.time_since_epoch().count())).add(uint64_t(size)).key();
  return cache.get<ImportedScene>("import", key, [&] {
    auto scene = std::make_shared<const ImportedScene>(import_file(file, where));
    size_t bytes = 0;
    for (const ObjectDesc& object : scene->objects)
      if (object.mesh) bytes += mesh_bytes(*object.mesh);
    return Prepared<ImportedScene>{std::move(scene), bytes};
  });
}

// The clip of `animation` that plays for `choice` (kAllClips: every clip).
// The default plays every clip unless two move the same property of a node
// (alternative takes), then the first, with a warning naming the others.
int chosen_clip(const GltfSceneAnimation& animation, const ClipChoice& choice, const std::string& file,
                std::vector<SceneWarning>& warnings) {
  const std::vector<GltfClip>& clips = animation.clips();
  auto clip_label = [&](size_t c) { return clips[c].name.empty() ? "#" + std::to_string(c) : "'" + clips[c].name + "'"; };
  switch (choice.kind) {
    case ClipChoice::Kind::All: return kAllClips;
    case ClipChoice::Kind::Index:
      if (clips.empty()) return kAllClips;
      if (choice.index >= int(clips.size()))
        throw_input_error(choice.where, "clip " + std::to_string(choice.index) + " does not exist: '" + file + "' has " +
                                            std::to_string(clips.size()) + (clips.size() == 1 ? " animation" : " animations") +
                                            " (0–" + std::to_string(clips.size() - 1) + ")");
      return choice.index;
    case ClipChoice::Kind::Name: {
      std::vector<std::string> names;
      for (size_t c = 0; c < clips.size(); ++c) {
        if (clips[c].name == choice.name) return int(c);
        names.push_back(clips[c].name);
      }
      if (clips.empty()) return kAllClips;
      std::string message = "'" + file + "' has no animation named '" + choice.name + "'";
      const std::string suggestion = closest_match(choice.name, names);
      if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
      message += " (its animations:";
      for (size_t c = 0; c < clips.size(); ++c) message += " " + clip_label(c);
      throw_input_error(choice.where, message + ")");
    }
    case ClipChoice::Kind::Default: break;
  }
  if (clips.size() <= 1 || !animation.clips_overlap()) return kAllClips;
  std::string others;
  for (size_t c = 1; c < clips.size(); ++c) others += (c > 1 ? ", " : "") + clip_label(c);
  warnings.push_back({"unplayed animations", file + ": has " + std::to_string(clips.size()) +
                                                 " animations of the same nodes; playing the first, " + clip_label(0) +
                                                 ", not " + others + " (choose one with --animation NAME|INDEX|all)"});
  return 0;
}

// The files of one scene at one moment of its animation, with what they
// hold that is not used (warnings) and their clips.
class MeshFileCache {
 public:
  MeshFileCache(PreparationCache& cache, double seconds, ClipChoice clip)
      : cache_(cache), seconds_(seconds), clip_(std::move(clip)) {}
  const ImportedScene& get(const fs::path& file, const SourceLocation& where) {
    auto found = files_.find(file.string());
    if (found == files_.end()) {
      const std::shared_ptr<const ImportedScene> imported = imported_file(cache_, file, where);
      warnings.insert(warnings.end(), imported->warnings.begin(), imported->warnings.end());
      int clip = kAllClips;
      if (imported->animation) {
        const GltfSceneAnimation& animation = *imported->animation;
        clip = chosen_clip(animation, clip_, file.string(), warnings);
        for (size_t c = 0; c < animation.clips().size(); ++c)
          clips.push_back(ClipInfo{file.string(), int(c), animation.clips()[c].name, animation.clips()[c].start,
                                   animation.clips()[c].end, clip == kAllClips || clip == int(c)});
      }
      found = files_.emplace(file.string(), imported->animation ? imported_scene_at(*imported, seconds_, clip) : *imported).first;
    }
    return found->second;
  }

  std::vector<SceneWarning> warnings;
  std::vector<ClipInfo> clips;

 private:
  PreparationCache& cache_;
  double seconds_;
  ClipChoice clip_;
  std::map<std::string, ImportedScene> files_;
};

void read_objects(const Parameters& root, const JsonDocument& document, MeshFileCache& files, std::vector<ObjectDesc>& out) {
  if (!root.has("objects")) return;
  const std::vector<Parameters> objects = root.child_array("objects");
  for (size_t i = 0; i < objects.size(); ++i) {
    const Parameters& p = objects[i];
    const ParameterTable& keys = object_parameter_table();
    const std::string mesh = read_required_string(p, keys["mesh"]);
    const SourceLocation mesh_where = p.location("mesh");
    const std::string name = read_string(p, keys["name"]);
    const Mat4f transform = read_transform(p);
    const std::string style = read_string(p, keys["style"]);
    const int subdivision = read_int(p, keys["subdivision"]);
    p.finish();
    auto add = [&](const ObjectDesc& piece, const std::string& default_name, const Mat4f& local,
                   const std::string& source) {
      ObjectDesc object = piece;
      object.name = name.empty() ? default_name : name;
      check_subdivision_budget(object.mesh->triangles.size(), subdivision, "'" + object.name + "'", p.location("subdivision"));
      object.mesh_source = source;
      object.transform = transform * local;
      object.style = style;
      object.subdivision = subdivision;
      object.where = p.location();
      out.push_back(std::move(object));
    };
    if (mesh.rfind("builtin:", 0) == 0) {
      const std::string builtin = mesh.substr(8);
      ObjectDesc piece;
      piece.mesh = builtin_mesh(builtin, mesh_where);
      add(piece, builtin, Mat4f::Identity(), mesh);
      continue;
    }
    const fs::path file = document.resolve_file(mesh, mesh_where);
    const ImportedScene& imported = files.get(file, mesh_where);
    if (imported.objects.empty()) throw_input_error(mesh_where, "mesh file '" + mesh + "' contains no triangle mesh");
    for (size_t k = 0; k < imported.objects.size(); ++k) {
      const ObjectDesc& piece = imported.objects[k];
      const std::string piece_name = imported.objects.size() == 1 ? fs::path(mesh).stem().string() : piece.name;
      add(piece, piece_name, piece.transform, piece.mesh_source.empty() ? mesh : piece.mesh_source);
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
      entry.file = read_required_string(p, import_parameter_table()["file"]);
      entry.where = p.location("file");
      entry.style = read_string(p, import_parameter_table()["style"]);
      entry.subdivision = read_int(p, import_parameter_table()["subdivision"]);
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

Json default_lights_json(const CameraDesc& camera) {
  // In the camera's frame (x right, y up, z toward the viewer): a warm key
  // light from the upper left, a cool fill from the right, an ambient term.
  // For the default camera (at +Z, looking down −Z) these are world directions.
  // A camera too far out for float arithmetic (refused later, with its place,
  // by the render scene's coordinate check) gets the default camera's rig.
  Mat3f to_world = camera.to_world().topLeftCorner<3, 3>();
  if (!to_world.allFinite() || std::abs(to_world.determinant()) < 0.5f)
    to_world = CameraDesc().to_world().topLeftCorner<3, 3>();
  auto direction = [&](const Vec3f& in_camera) {
    const Vec3f world = (to_world * in_camera.normalized()).normalized();
    return Json::array({world.x(), world.y(), world.z()});
  };
  Json lights = Json::parse(R"([
    {"type": "directional", "name": "default key", "color": [1, 0.95, 0.88]},
    {"type": "directional", "name": "default fill", "color": [0.85, 0.9, 1], "intensity": 0.3, "shadows": false},
    {"type": "ambient", "name": "default ambient", "color": [0.8, 0.85, 1], "intensity": 0.2}
  ])");
  lights[0]["direction"] = direction(Vec3f(0.45f, -0.75f, -0.5f));
  lights[1]["direction"] = direction(Vec3f(-0.8f, -0.1f, -0.6f));
  return lights;
}

Json default_lights_json() { return default_lights_json(CameraDesc()); }

std::vector<LightDesc> default_lights(const CameraDesc& camera) {
  // Read from their JSON, so a scene that writes them out gets exactly these.
  const auto document =
      JsonDocument::from_json(Json::object({{"lights", default_lights_json(camera)}}), "default lights");
  std::vector<LightDesc> lights;
  for (const Parameters& light : Parameters(document, JsonPointer()).child_array("lights")) lights.push_back(read_light(light));
  return lights;
}

std::vector<LightDesc> default_lights() { return default_lights(CameraDesc()); }

void add_framing_points(const std::vector<ObjectDesc>& objects, std::vector<FramingPoints>& into) {
  if (into.size() < objects.size()) into.resize(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObjectDesc& object = objects[i];
    FramingPoints& target = into[i];
    // At most ~4096 vertices per object and frame: enough for the silhouette's extent.
    const size_t count = object.mesh->positions.size();
    const size_t stride = std::max<size_t>(1, count / 4096);
    for (size_t v = 0; v < count; v += stride) {
      const Vec3f world = transform_point(object.transform, object.mesh->positions[v]);
      if (!world.allFinite()) continue;
      target.points.push_back(world);
      target.lower = target.lower.cwiseMin(world);
      target.upper = target.upper.cwiseMax(world);
    }
  }
}

namespace {

// An object much thinner than it is wide (a ground plane, a backdrop) and much
// larger than everything else does not set the framing.
bool is_flat(const FramingPoints& object) {
  if (object.points.empty()) return false;
  const Vec3f extent = object.upper - object.lower;
  return extent.minCoeff() <= 0.02f * extent.maxCoeff();
}

}  // namespace

CameraDesc fit_camera(const std::vector<FramingPoints>& objects, float fov_degrees, float aspect) {
  CameraDesc camera;
  camera.fov_degrees = fov_degrees;
  camera.name = "automatic";
  Vec3f lower = Vec3f::Constant(std::numeric_limits<float>::infinity()), upper = -lower;
  for (const FramingPoints& object : objects)
    if (!is_flat(object)) {
      lower = lower.cwiseMin(object.lower);
      upper = upper.cwiseMax(object.upper);
    }
  const bool subject = (upper.array() >= lower.array()).all();
  const float subject_size = subject ? (upper - lower).maxCoeff() : 0.0f;
  std::vector<const FramingPoints*> used;
  for (const FramingPoints& object : objects) {
    if (object.points.empty()) continue;
    const bool backdrop = subject && is_flat(object) && (object.upper - object.lower).maxCoeff() > 1.5f * subject_size;
    if (!backdrop) used.push_back(&object);
  }
  if (used.empty()) return camera;
  lower = Vec3f::Constant(std::numeric_limits<float>::infinity());
  upper = -lower;
  for (const FramingPoints* object : used) {
    lower = lower.cwiseMin(object->lower);
    upper = upper.cwiseMax(object->upper);
  }
  const Vec3f center = 0.5f * (lower + upper);
  const Vec3f extent = upper - lower;
  // A three-quarter view from the front (glTF's +Z), 30° to the right and 20°
  // above; a subject much lower than it is wide or deep from 50° above.
  const float elevation = radians(extent.y() < 0.25f * std::max(extent.x(), extent.z()) ? 50.0f : 20.0f);
  const float azimuth = radians(30.0f);
  const Vec3f back(std::sin(azimuth) * std::cos(elevation), std::sin(elevation), std::cos(azimuth) * std::cos(elevation));
  const Vec3f right = Vec3f::UnitY().cross(back).normalized();
  const Vec3f up = back.cross(right);
  // The subject fills 90% of the frame in its limiting direction. With the
  // camera at center + D·back + sx·right + sy·up looking down −back, a point
  // (x, y, z) in that frame is inside when |x − sx| ≤ tx·(D − z) and
  // |y − sy| ≤ ty·(D − z); the smallest D and its shift solve the two
  // one-sided bounds of each axis exactly.
  const float fill = 0.9f;
  const float ty = std::tan(radians(fov_degrees) * 0.5f) * fill;
  const float tx = ty * std::max(aspect, 1e-3f);
  float a = -std::numeric_limits<float>::infinity(), b = a, c = a, e = a, z_max = a;
  for (const FramingPoints* object : used)
    for (const Vec3f& p : object->points) {
      const Vec3f q = p - center;
      const float x = q.dot(right), y = q.dot(up), z = q.dot(back);
      a = std::max(a, x + tx * z);
      b = std::max(b, -x + tx * z);
      c = std::max(c, y + ty * z);
      e = std::max(e, -y + ty * z);
      z_max = std::max(z_max, z);
    }
  const float radius = std::max(1e-6f, 0.5f * extent.norm());
  const float distance = std::max({(a + b) / (2.0f * tx), (c + e) / (2.0f * ty), z_max + 1e-3f * radius});
  const Vec3f target = center + 0.5f * (a - b) * right + 0.5f * (c - e) * up;
  camera.look_at = target;
  camera.position = target + distance * back;
  return camera;
}

CameraDesc frame_objects(const std::vector<ObjectDesc>& objects, float fov_degrees, float aspect) {
  std::vector<FramingPoints> points;
  add_framing_points(objects, points);
  return fit_camera(points, fov_degrees, aspect);
}

namespace {

// The camera as a scene's "camera" object, so --set camera.KEY edits one key of it.
Json camera_json(const CameraDesc& camera) {
  auto vec = [](const Vec3f& v) { return Json::array({v.x(), v.y(), v.z()}); };
  Json out = Json::object();
  out["type"] = camera.type == CameraType::Orthographic ? "orthographic" : "perspective";
  if (camera.type == CameraType::Orthographic) out["height"] = camera.ortho_height;
  else out["fov"] = camera.fov_degrees;
  // The point looked at is kept (so a new position still looks at it); a
  // camera given by a matrix (a file's) looks at one unit ahead.
  const Mat4f to_world = camera.to_world();
  const Vec3f position = to_world.block<3, 1>(0, 3);
  out["position"] = vec(position);
  out["look_at"] = vec(camera.camera_to_world ? Vec3f(position - to_world.block<3, 1>(0, 2)) : camera.look_at);
  out["up"] = vec(camera.camera_to_world ? Vec3f(to_world.block<3, 1>(0, 1)) : camera.up);
  if (!camera.name.empty()) out["name"] = camera.name;
  return out;
}

bool is_camera_key(const std::string& assignment) {
  return assignment.rfind("camera.", 0) == 0;
}

// An empty `render` object lets --set render.width=… work on any scene, and an
// empty `animation` block --animation (animation.clip=…).
void add_blocks_for_overrides(JsonDocument& document, const std::vector<std::string>& overrides) {
  if (!document.root().is_object()) return;
  if (!document.root().contains("render")) document.root()["render"] = Json::object();
  if (!document.root().contains("animation") &&
      std::any_of(overrides.begin(), overrides.end(), [](const std::string& o) { return o.rfind("animation.", 0) == 0; }))
    document.root()["animation"] = Json::object();
}

std::string camera_label(const CameraDesc& camera, size_t index) {
  return camera.name.empty() ? "#" + std::to_string(index) : "'" + camera.name + "'";
}

}  // namespace

SceneDesc load_scene_document(std::shared_ptr<JsonDocument> document, const std::vector<std::string>& overrides,
                              std::optional<double> frame) {
  SceneLoadOptions options;
  options.frame = frame;
  return load_scene_document(std::move(document), overrides, options);
}

SceneDesc load_scene_document(std::shared_ptr<JsonDocument> document, const std::vector<std::string>& all_overrides,
                              const SceneLoadOptions& options) {
  // The importers check the files they open themselves (glTF buffers, OBJ materials) against this.
  const ScopedFileConfinement confinement(document->confined_folder());
  // Without the caller's cache, one for this load: the animation's range and the objects import a file once.
  PreparationCache this_load;
  PreparationCache& cache = options.cache ? *options.cache : this_load;
  // camera.KEY overrides edit whichever camera is chosen, so they wait until it is.
  std::vector<std::string> overrides, camera_overrides;
  for (const std::string& assignment : all_overrides)
    (is_camera_key(assignment) ? camera_overrides : overrides).push_back(assignment);
  add_blocks_for_overrides(*document, overrides);
  for (const std::string& assignment : overrides) apply_override(*document, assignment);
  if (!document->root().is_object())
    throw_input_error(document->locate(JsonPointer()), "a scene file must hold a JSON object");
  // The animation is evaluated after --set (which may edit it), and --set is
  // applied again afterwards, so a value given on the command line wins over a track.
  const Animation animation = read_animation(document);
  // Without a frame: the first of the range, which imported glTF animation may set.
  const double at_frame =
      options.frame ? *options.frame : double(read_scene_animation(*document, {}, &cache).first_frame);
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

  // Frame f is time f/fps, as Blender exports and imports glTF.
  MeshFileCache files(cache, animation.seconds(at_frame), animation.clip);
  for (const ImportEntry& entry : read_import_entries(root)) {
    const fs::path file = document->resolve_file(entry.file, entry.where);
    const ImportedScene& imported = files.get(file, entry.where);
    for (ObjectDesc object : imported.objects) {
      object.transform = entry.transform * object.transform;
      object.style = entry.style;
      object.subdivision = entry.subdivision;
      scene.objects.push_back(std::move(object));
    }
    scene.file_cameras.insert(scene.file_cameras.end(), imported.cameras.begin(), imported.cameras.end());
    scene.lights.insert(scene.lights.end(), imported.lights.begin(), imported.lights.end());
  }
  read_objects(root, *document, files, scene.objects);
  if (scene.objects.empty()) throw_input_error(document->locate(JsonPointer()), "the scene has no objects to render");

  if (root.has("lights")) {
    for (const Parameters& light : root.child_array("lights")) scene.lights.push_back(read_light(light));
  }

  read_styles(root, scene);
  assign_styles(root, scene, &read_transform);
  scene.paints = root.optional_child("paints");

  // The camera: the scene's own "camera" object; else "camera": NAME | INDEX
  // of an imported file's cameras, or "auto"; by default the first file
  // camera, else the automatic one.
  const bool size_given = root.has("render") && (root.child("render").has("width") || root.child("render").has("height"));
  const float aspect = float(scene.render.width) / float(scene.render.height);
  auto automatic_camera = [&] {
    return options.shot_camera ? *options.shot_camera : frame_objects(scene.objects, 40.0f, aspect);
  };
  const Json* choice = root.has("camera") ? &root.get_json("camera") : nullptr;
  int chosen_file_camera = -1;
  if (choice && choice->is_object()) {
    for (const std::string& assignment : camera_overrides) apply_override(*document, assignment);
    scene.camera = read_camera(root.child("camera"));
    scene.camera_source = "scene";
  } else {
    const SourceLocation where = choice ? root.location("camera") : document->locate(JsonPointer());
    if (!choice) {
      chosen_file_camera = scene.file_cameras.empty() ? -1 : 0;
    } else if (choice->is_string() && choice->get<std::string>() == "auto") {
      chosen_file_camera = -1;
    } else if (choice->is_number_integer()) {
      const long long index = choice->get<long long>();
      if (index < 0 || index >= (long long)scene.file_cameras.size())
        throw_input_error(where, "camera " + std::to_string(index) + " does not exist: the imported files have " +
                                     std::to_string(scene.file_cameras.size()) +
                                     (scene.file_cameras.size() == 1 ? " camera" : " cameras") +
                                     " (use \"auto\" for the automatic one)");
      chosen_file_camera = int(index);
    } else if (choice->is_string()) {
      std::vector<std::string> names{"auto"};
      for (size_t c = 0; c < scene.file_cameras.size() && chosen_file_camera < 0; ++c) {
        if (scene.file_cameras[c].name == choice->get<std::string>()) chosen_file_camera = int(c);
        names.push_back(scene.file_cameras[c].name);
      }
      if (chosen_file_camera < 0) {
        std::string message = "no camera named '" + choice->get<std::string>() + "'";
        const std::string suggestion = closest_match(choice->get<std::string>(), names);
        if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
        message += " (cameras:";
        for (const std::string& name : names) message += " '" + name + "'";
        throw_input_error(where, message + ")");
      }
    } else {
      root.fail("camera", "camera must be an object {position, look_at, …}, the name or index of an imported "
                          "file's camera, or \"auto\"");
    }
    if (chosen_file_camera >= 0) {
      scene.camera = scene.file_cameras[chosen_file_camera];
      scene.camera_source = "file";
    } else {
      scene.camera = automatic_camera();
      scene.camera_source = "automatic";
    }
    if (!camera_overrides.empty()) {
      // Written out whole, so each override edits one key of the camera in use.
      const std::optional<float> aspect_ratio = scene.camera.aspect_ratio;
      document->root()["camera"] = camera_json(scene.camera);
      for (const std::string& assignment : camera_overrides) apply_override(*document, assignment);
      const std::string source = scene.camera_source;
      scene.camera = read_camera(root.child("camera"));
      scene.camera.aspect_ratio = aspect_ratio;
      scene.camera_source = source;
    }
    // A glTF camera carries the aspect ratio it was framed for (Blender's
    // render size); keep it so the framing is exactly the exporter's.
    if (chosen_file_camera >= 0 && scene.camera.aspect_ratio && !size_given)
      scene.render.height = std::max(1, int(std::lround(float(scene.render.width) / *scene.camera.aspect_ratio)));
  }
  if (!scene.file_cameras.empty() && (scene.file_cameras.size() > 1 || chosen_file_camera < 0)) {
    std::string message = "the imported cameras";
    for (size_t c = 0; c < scene.file_cameras.size(); ++c) message += " " + camera_label(scene.file_cameras[c], c);
    message += chosen_file_camera >= 0 ? "; using " + camera_label(scene.file_cameras[chosen_file_camera], chosen_file_camera)
                                       : "; using the scene's own camera";
    if (scene.camera_source == "automatic") message = "the imported cameras are not used: the camera is the automatic one";
    files.warnings.push_back({"unused cameras", message + " (choose with --camera NAME|INDEX|auto)"});
  }
  // Without lights of its own a scene gets the default rig, placed relative to the camera.
  if (scene.lights.empty()) scene.lights = default_lights(scene.camera);
  // One warning per kind.
  for (SceneWarning& warning : files.warnings)
    if (std::none_of(scene.warnings.begin(), scene.warnings.end(),
                     [&](const SceneWarning& w) { return w.kind == warning.kind; }))
      scene.warnings.push_back(std::move(warning));
  scene.clips = std::move(files.clips);
  root.accept("animation");  // read by read_animation above
  root.finish();
  return scene;
}

std::optional<CameraDesc> fit_shot_camera(const JsonDocument& base, const std::vector<std::string>& overrides,
                                          const std::vector<int>& frames, PreparationCache* cache) {
  PreparationCache these_frames;  // without the caller's: the frames import each file once
  std::vector<FramingPoints> points;
  float aspect = 1.0f;
  float fov = 40.0f;
  for (const int frame : frames) {
    SceneLoadOptions options;
    options.frame = double(frame);
    options.cache = cache ? cache : &these_frames;
    const SceneDesc scene = load_scene_document(std::make_shared<JsonDocument>(base), overrides, options);
    if (scene.camera_source != "automatic") return std::nullopt;
    add_framing_points(scene.objects, points);
    aspect = float(scene.render.width) / float(scene.render.height);
  }
  if (frames.empty()) return std::nullopt;
  return fit_camera(points, fov, aspect);
}

std::shared_ptr<JsonDocument> read_scene_document(const fs::path& file) {
  const SourceLocation where{file.string()};
  require_regular_file(file, where, "scene");
  if (is_json(file)) return JsonDocument::parse_file(file);
  // A glTF or mesh file: a scene of just that file, framed automatically when it has no camera.
  Json scene = Json::object();
  scene["render"] = Json::object();
  if (is_gltf(file)) {
    // An entry, not a bare path, so --set import.0.subdivision=1 (or .style, .transform) reaches it.
    scene["import"] = Json::array({Json{{"file", fs::absolute(file).string()}}});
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

Animation read_scene_animation(const JsonDocument& base, const std::vector<std::string>& overrides,
                               PreparationCache* cache) {
  PreparationCache this_read;  // without the caller's
  const ScopedFileConfinement confinement(base.confined_folder());
  auto document = std::make_shared<JsonDocument>(base);
  std::vector<std::string> scene_overrides;
  for (const std::string& assignment : overrides)
    if (!is_camera_key(assignment)) scene_overrides.push_back(assignment);
  add_blocks_for_overrides(*document, scene_overrides);
  for (const std::string& assignment : scene_overrides) apply_override(*document, assignment);
  Animation animation = read_animation(document);
  const Json& root = document->root();
  if (animation.declared && root["animation"].contains("frames")) return animation;
  // No frame range of its own: that of the longest imported glTF animation.
  const std::vector<std::string> imports = import_files(root);
  // The span of the clips that play, of every imported glTF file with an animation.
  bool any = false;
  double start = 0.0, end = 0.0;
  for (const std::string& path : imports) {
    const fs::path file = document->resolve_file(path, document->locate(JsonPointer("/import")));
    std::error_code error;
    if (!is_gltf(file) || !fs::exists(file, error)) continue;  // the scene load reports it
    const std::shared_ptr<const ImportedScene> imported =
        imported_file(cache ? *cache : this_read, file, document->locate(JsonPointer("/import")));
    if (!imported->animation || imported->animation->clips().empty()) continue;
    std::vector<SceneWarning> unused;
    const int clip = chosen_clip(*imported->animation, animation.clip, file.string(), unused);
    start = any ? std::min(start, imported->animation->start(clip)) : imported->animation->start(clip);
    end = any ? std::max(end, imported->animation->end(clip)) : imported->animation->end(clip);
    any = true;
  }
  // Frame f is time f/fps: the keys span frames round(start·fps) … round(end·fps).
  if (any) {
    animation.first_frame = int(std::lround(start * animation.fps));
    animation.last_frame = std::max(animation.first_frame, int(std::lround(end * animation.fps)));
  }
  return animation;
}

}  // namespace limner
