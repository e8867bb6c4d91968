#include "python/scene.h"

#include "render/render_scene.h"
#include "scene/light_type_name.h"
#include "scene/scene_loader.h"
#include "serve/parameter_schema.h"

#include <pybind11/stl.h>

#include <filesystem>

namespace py = pybind11;

namespace limner::python {

namespace {

namespace fs = std::filesystem;

// Python values and JSON pass through Python's json module, which knows every
// Python type JSON has (and rejects the rest with a TypeError).
std::string to_json_text(const py::handle& value) {
  return py::module_::import("json").attr("dumps")(value, py::arg("allow_nan") = false).cast<std::string>();
}
py::object from_json(const Json& value) { return py::module_::import("json").attr("loads")(value.dump()); }

py::list vec3(const Vec3f& v) { return py::cast(std::vector<float>{v.x(), v.y(), v.z()}); }

py::dict camera_info(const CameraDesc& camera) {
  py::dict info;
  const Mat4f to_world = camera.to_world();
  info["name"] = camera.name;
  info["type"] = camera.type == CameraType::Perspective ? "perspective" : "orthographic";
  if (camera.type == CameraType::Perspective) info["fov"] = camera.fov_degrees;
  else info["height"] = camera.ortho_height;
  info["position"] = vec3(to_world.block<3, 1>(0, 3));
  info["direction"] = vec3(-to_world.block<3, 1>(0, 2));
  return info;
}

py::dict material_info(const Material& material) {
  py::dict info;
  info["name"] = material.name;
  const Vec4f& factor = material.base_color_factor;
  info["base_color"] = py::cast(std::vector<float>{factor.x(), factor.y(), factor.z(), factor.w()});
  info["texture"] = material.base_color_texture ? py::object(py::str(material.base_color_texture->source)) : py::none();
  info["alpha_mode"] = alpha_mode_name(material.alpha_mode);
  return info;
}

// What `limner info` prints, as Python values.
py::dict scene_info(const SceneDesc& scene, const Animation& animation) {
  py::dict info;
  info["source"] = scene.source;
  const RenderSettings& render = scene.render;
  info["render"] = py::dict(py::arg("width") = render.width, py::arg("height") = render.height,
                            py::arg("spp") = render.spp, py::arg("seed") = render.seed,
                            py::arg("paper") = format_hex_color(render.paper));
  py::dict camera = camera_info(scene.camera);
  camera["source"] = scene.camera_source.empty() ? std::string("scene") : scene.camera_source;
  info["camera"] = camera;
  py::list cameras;
  for (const CameraDesc& file_camera : scene.file_cameras) cameras.append(camera_info(file_camera));
  info["cameras"] = cameras;
  info["frames"] = py::make_tuple(animation.first_frame, animation.last_frame);
  info["fps"] = animation.fps;
  py::list clips;
  for (const ClipInfo& clip : scene.clips)
    clips.append(py::dict(py::arg("index") = clip.index, py::arg("name") = clip.name, py::arg("file") = clip.file,
                          py::arg("start") = clip.start, py::arg("end") = clip.end, py::arg("playing") = clip.playing));
  info["clips"] = clips;
  py::list lights;
  for (const LightDesc& light : scene.lights) {
    py::dict entry(py::arg("type") = light_type_name(light.type), py::arg("name") = light.name,
                   py::arg("color") = format_hex_color(light.color), py::arg("intensity") = light.intensity);
    if (light.type == LightType::Directional || light.type == LightType::Spot) entry["direction"] = vec3(light.direction);
    if (light.type == LightType::Point || light.type == LightType::Spot) entry["position"] = vec3(light.position);
    lights.append(entry);
  }
  info["lights"] = lights;
  py::list objects, materials;
  std::vector<const Material*> seen;
  for (const ObjectDesc& object : scene.objects) {
    const StyleDesc* style = scene.find_style(object.style);
    py::dict entry(py::arg("name") = object.name, py::arg("mesh") = object.mesh_source,
                   py::arg("triangles") = object.mesh->triangle_count(), py::arg("vertices") = object.mesh->vertex_count(),
                   py::arg("look") = style ? style->look : std::string("phong"),
                   py::arg("style") = style ? py::object(py::str(style->name)) : py::none(),
                   py::arg("subdivision") = object.subdivision,
                   py::arg("position") = vec3(object.transform.block<3, 1>(0, 3)));
    entry["material"] = object.material ? py::object(py::str(object.material->name)) : py::none();
    objects.append(entry);
    if (object.material && std::find(seen.begin(), seen.end(), object.material.get()) == seen.end()) {
      seen.push_back(object.material.get());
      materials.append(material_info(*object.material));
    }
  }
  info["objects"] = objects;
  info["materials"] = materials;
  py::list styles;
  for (const StyleDesc& style : scene.styles) styles.append(py::dict(py::arg("name") = style.name, py::arg("look") = style.look));
  info["styles"] = styles;
  py::list warnings;
  for (const SceneWarning& warning : scene.warnings) warnings.append(warning.message);
  info["warnings"] = warnings;
  return info;
}

std::shared_ptr<const JsonDocument> document_from(const py::object& source, const py::object& directory) {
  if (source.is_none()) return demo_scene_document();
  if (py::isinstance<py::dict>(source)) {
    // Relative paths in the dict (meshes, imports, images) are read from `directory`, else the current folder.
    const fs::path folder = directory.is_none() ? fs::current_path() : fs::path(py::str(directory).cast<std::string>());
    auto document = JsonDocument::parse_text(to_json_text(source), "<dict>", folder);
    document->omit_lines_from_locations();  // the text is json.dumps', not the user's
    return document;
  }
  const py::object fspath = py::module_::import("os").attr("fspath");
  return read_scene_document(fspath(source).cast<std::string>());
}

}  // namespace

Scene::Scene(std::shared_ptr<const JsonDocument> base) : base_(std::move(base)) { loaded_ = check(overrides_); }

std::shared_ptr<JsonDocument> Scene::check(const std::vector<std::string>& overrides) const {
  const Shot shot(base_, overrides, cache_.get());
  SceneDesc scene = shot.load_frame(shot.animation().first_frame);
  cache_->begin_render();
  RenderSceneOptions options;
  options.cache = cache_.get();  // what the check prepares, the render reuses
  const RenderScene built(scene, options);  // the looks' parameters are read here
  return scene.document;
}

Scene::CheckedEdit Scene::check_edits(std::vector<std::string> overrides) const {
  std::shared_ptr<JsonDocument> loaded = check(overrides);
  return CheckedEdit{std::move(overrides), std::move(loaded)};
}

void Scene::apply(CheckedEdit edit) {
  overrides_ = std::move(edit.overrides);
  loaded_ = std::move(edit.loaded);
}

namespace {

// Checks the edit without the GIL (loading may take a while), keeps it with the GIL.
void edit_scene(Scene& scene, const std::string& assignment) {
  std::vector<std::string> overrides = scene.overrides();
  overrides.push_back(assignment);
  std::optional<Scene::CheckedEdit> edit;
  {
    py::gil_scoped_release unlocked;
    edit.emplace(scene.check_edits(std::move(overrides)));
  }
  scene.apply(std::move(*edit));
}

}  // namespace

Json Scene::schema() const {
  return build_parameter_schema(make_watercolor_layers_explicit(*loaded_), cache_.get());
}

Json Scene::get(const std::string& key) const {
  const Json* node = &loaded_->root();
  std::string walked;
  for (const std::string& segment : split_dotted_path(key)) {
    const Json* next = nullptr;
    if (node->is_object() && node->contains(segment)) {
      next = &(*node)[segment];
    } else if (node->is_array() && !segment.empty() && segment.find_first_not_of("0123456789") == std::string::npos &&
               segment.size() < 10 && std::stoul(segment) < node->size()) {
      next = &(*node)[std::stoul(segment)];
    }
    if (!next) {
      std::string message = "the scene has no '" + (walked.empty() ? segment : walked + "." + segment) + "'";
      if (node->is_object()) {
        std::vector<std::string> keys;
        for (const auto& item : node->items()) keys.push_back(item.key());
        const std::string suggestion = closest_match(segment, keys);
        if (!suggestion.empty()) message += " — did you mean '" + (walked.empty() ? suggestion : walked + "." + suggestion) + "'?";
      } else if (node->is_array()) {
        message += " (" + std::to_string(node->size()) + (node->size() == 1 ? " element)" : " elements)");
      }
      throw_input_error(SourceLocation{"scene[\"" + key + "\"]"}, message);
    }
    node = next;
    walked = walked.empty() ? segment : walked + "." + segment;
  }
  return *node;
}

void bind_scene(py::module_& module) {
  py::class_<Scene>(module, "Scene", R"(A scene to render: a limner JSON, glTF or mesh file, a dict in the scene
format (docs/scene-format.md), or None for the built-in demo.

Edits take the dotted paths of `limner render --set` and are checked as it
checks them: scene["styles.wc.layers.0.paint"] = "cerulean_blue" raises
limner.BadInput, with the location, for a bad path or value and keeps nothing.)")
      .def(py::init([](const py::object& source, const py::object& directory) {
             std::shared_ptr<const JsonDocument> document = document_from(source, directory);
             py::gil_scoped_release unlocked;  // loading may import and subdivide meshes
             return Scene(std::move(document));
           }),
           py::arg("source") = py::none(), py::arg("directory") = py::none(),
           "Loads SOURCE (a path, a dict, or None for the demo). DIRECTORY: where a dict's relative paths are read "
           "from (default: the current folder).")
      .def(
          "set",
          [](Scene& scene, const std::string& assignment) { edit_scene(scene, assignment); },
          py::arg("assignment"), "Applies KEY=VALUE exactly as `limner render --set KEY=VALUE` does.")
      .def("__setitem__",
           [](Scene& scene, const std::string& key, const py::object& value) {
             edit_scene(scene, key + "=" + to_json_text(value));
           })
      .def("__getitem__", [](const Scene& scene, const std::string& key) { return from_json(scene.get(key)); })
      .def("__contains__",
           [](const Scene& scene, const std::string& key) {
             try {
               scene.get(key);
               return true;
             } catch (const Error&) {
               return false;
             }
           })
      .def_property_readonly("overrides", &Scene::overrides, "The edits made so far, as --set arguments.")
      .def_property_readonly("frames",
                             [](const Scene& scene) {
                               const Animation& animation = scene.shot().animation();
                               return py::make_tuple(animation.first_frame, animation.last_frame);
                             },
                             "(first, last) frame of the scene's animation.")
      .def_property_readonly("fps", [](const Scene& scene) { return scene.shot().animation().fps; })
      .def("copy", [](const Scene& scene) { return Scene(scene); },
           "An independent copy with the same edits (it shares the preparation cache, which is keyed by content).")
      .def(
          "cache_stats",
          [](const Scene& scene) {
            py::list kinds;
            for (const PreparationKindStats& s : scene.cache().stats()) {
              py::dict kind;
              kind["kind"] = s.kind;
              kind["entries"] = s.entries;
              kind["bytes"] = s.bytes;
              kind["hits"] = s.hits;
              kind["misses"] = s.misses;
              kind["builds"] = s.builds;
              kind["build_seconds"] = s.build_seconds;
              kind["evictions"] = s.evictions;
              kinds.append(kind);
            }
            return kinds;
          },
          "What the scene's preparation cache did, as `limner render --stats` prints it: one dict per kind "
          "(kind, entries, bytes, hits, misses, builds, build_seconds, evictions).")
      .def(
          "info",
          [](const Scene& scene, std::optional<int> frame) {
            const Shot shot = scene.shot();  // with the GIL: the edits are read as they are now
            std::optional<SceneDesc> loaded;
            {
              py::gil_scoped_release unlocked;
              loaded.emplace(shot.load_frame(frame.value_or(shot.animation().first_frame)));
            }
            return scene_info(*loaded, shot.animation());
          },
          py::arg("frame") = py::none(),
          "What `limner info` prints, as a dict: render settings, camera and the files' cameras, clips, lights, "
          "objects, materials, styles, warnings.")
      .def(
          "schema",
          [](const Scene& scene) {
            Json schema;
            {
              py::gil_scoped_release unlocked;  // loads the scene and builds its looks, several times
              schema = scene.schema();
            }
            return from_json(schema);
          },
          "Every value the scene's readers read, one dict per value, as `limner serve`'s panels list them "
          "(docs/serve.md): path (a JSON pointer), group, key, type, default, value, min/max, slider_min/"
          "slider_max/step, choices, description. Watercolor styles without layers list their two built-in layers.")
      .def("__repr__", [](const Scene& scene) {
        std::string text = "<limner.Scene " + scene.shot().base().file_label();
        for (const std::string& assignment : scene.overrides()) text += " --set " + assignment;
        return text + ">";
      });
}

}  // namespace limner::python
