#include "app/commands.h"
#include "app/scene_arguments.h"

#include "core/color.h"
#include "render/render_scene.h"
#include "scene/light_type_name.h"
#include "scene/scene_loader.h"

#include <cmath>

#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

namespace limner::app {

namespace {

std::string format_vec3(const Vec3f& v) {
  std::ostringstream out;
  out << std::setprecision(4) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

// One line: what the looks paint an object in (docs/assets.md).
void print_material(std::ostream& out, const Material& material, bool vertex_colors) {
  const Vec4f& factor = material.base_color_factor;
  out << "    material '" << material.name << "': base colour " << format_hex_color(factor.head<3>().array());
  if (factor.w() < 1.0f) out << " alpha " << factor.w();
  if (material.alpha_mode != AlphaMode::Opaque) {
    out << ", alpha " << alpha_mode_name(material.alpha_mode);
    if (material.alpha_mode == AlphaMode::Mask) out << " (cutoff " << material.alpha_cutoff << ")";
  }
  if (material.base_color_texture) {
    const MaterialTexture& texture = *material.base_color_texture;
    out << ", texture '" << texture.source << "'";
    if (texture.image)
      out << " " << texture.image->width() << "x" << texture.image->height() << " (TEXCOORD_" << texture.texcoord
          << (texture.transform.is_identity() ? "" : ", transformed") << ")";
    else
      out << " not used: " << texture.problem;
  }
  if (vertex_colors && material.vertex_colors) out << ", vertex colours";
  out << "\n";
}

int run_info(const SceneArguments& arguments) {
  const SceneDesc scene = load_scene(arguments);
  std::set<std::string> warned;
  print_scene_warnings(scene, warned);
  std::ostream& out = std::cout;
  const RenderSettings& render = scene.render;
  out << "scene: " << scene.source << "\n";
  out << "render: " << render.width << "x" << render.height << ", " << render.spp << " spp, seed " << render.seed
      << ", paper " << format_hex_color(render.paper) << ", filter "
      << (render.filter == PixelFilter::Box ? "box" : "tent") << " radius " << render.filter_radius << "\n";
  const CameraDesc& camera = scene.camera;
  out << "camera: " << (camera.type == CameraType::Perspective ? "perspective" : "orthographic");
  if (!camera.name.empty()) out << " '" << camera.name << "'";
  if (camera.type == CameraType::Perspective)
    out << ", fov " << camera.fov_degrees << " deg (vertical)";
  else
    out << ", height " << camera.ortho_height;
  if (camera.aspect_ratio) out << ", aspect " << *camera.aspect_ratio;
  const Mat4f to_world = camera.to_world();
  out << ", position " << format_vec3(to_world.block<3, 1>(0, 3)) << ", looking "
      << format_vec3(-to_world.block<3, 1>(0, 2)) << " (" << (scene.camera_source.empty() ? "scene" : scene.camera_source)
      << ")\n";
  if (!scene.file_cameras.empty()) {
    out << "file cameras: " << scene.file_cameras.size() << " (--camera NAME|INDEX|auto)\n";
    for (size_t c = 0; c < scene.file_cameras.size(); ++c) {
      const CameraDesc& file_camera = scene.file_cameras[c];
      out << "  " << c << " '" << file_camera.name << "': "
          << (file_camera.type == CameraType::Perspective ? "perspective" : "orthographic") << ", position "
          << format_vec3(file_camera.to_world().block<3, 1>(0, 3)) << "\n";
    }
  }
  if (!scene.clips.empty()) {
    const Animation animation = read_scene_animation(*scene.document);
    out << "animations: " << scene.clips.size() << " at " << animation.fps << " fps (--animation NAME|INDEX|all)\n";
    for (const ClipInfo& clip : scene.clips) {
      std::ostringstream span;
      span << std::setprecision(4) << clip.start << "-" << clip.end << " s";
      out << "  " << clip.index << " '" << clip.name << "': " << span.str() << " (" << clip.end - clip.start
          << " s), frames " << std::lround(clip.start * animation.fps) << "-" << std::lround(clip.end * animation.fps)
          << (clip.playing ? ", playing" : "") << "\n";
    }
  }
  out << "lights: " << scene.lights.size() << "\n";
  for (const LightDesc& light : scene.lights) {
    out << "  " << light_type_name(light.type);
    if (!light.name.empty()) out << " '" << light.name << "'";
    out << ", colour " << format_hex_color(light.color) << ", intensity " << light.intensity;
    if (light.type == LightType::Directional || light.type == LightType::Spot) out << ", direction " << format_vec3(light.direction);
    if (light.type == LightType::Point || light.type == LightType::Spot) out << ", position " << format_vec3(light.position);
    if (light.type == LightType::Spot) out << ", cone " << light.inner_cone_degrees << "-" << light.outer_cone_degrees << " deg";
    out << "\n";
  }
  size_t total_triangles = 0;
  const std::vector<int> levels = RenderScene::subdivision_levels(scene);  // by render.dicing_rate
  out << "objects: " << scene.objects.size() << "\n";
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectDesc& object = scene.objects[i];
    total_triangles += object.mesh->triangle_count();
    const StyleDesc* style = scene.find_style(object.style);
    out << "  " << i << " '" << object.name << "': " << object.mesh->triangle_count() << " triangles, "
        << object.mesh->vertex_count() << " vertices (" << object.mesh_source << ")"
        << (object.mesh->has_uvs() ? ", uv" : "") << ", look " << (style ? style->look : std::string("phong"));
    if (style) out << " (style '" << style->name << "')";
    if (object.subdivision > 0) out << ", subdivision " << object.subdivision;
    if (levels[i] != object.subdivision)
      out << " (rendered at level " << levels[i] << ": the image shows no more, render.dicing_rate)";
    if (object.skin_joints > 0) out << ", skin of " << object.skin_joints << (object.skin_joints == 1 ? " joint" : " joints");
    if (object.morph_targets > 0)
      out << ", " << object.morph_targets << (object.morph_targets == 1 ? " morph target" : " morph targets");
    out << ", at " << format_vec3(object.transform.block<3, 1>(0, 3)) << "\n";
    if (object.material) print_material(out, *object.material, object.mesh->colors.size() > 0);
  }
  out << "total: " << total_triangles << " triangles before subdivision\n";
  out << "styles: " << scene.styles.size() << "\n";
  for (const StyleDesc& style : scene.styles) out << "  '" << style.name << "': look " << style.look << "\n";
  return 0;
}

}  // namespace

std::function<int()> add_info_command(CLI::App& app) {
  auto arguments = std::make_shared<SceneArguments>();
  CLI::App* command = app.add_subcommand("info", "Print what a scene loads: objects with triangle counts, materials, skins and morph targets,\nthe camera and the files' cameras, animations (clips, durations, frame ranges), lights, styles.");
  add_scene_arguments(*command, *arguments);
  command->footer("Examples:\n  limner info scene.json\n  limner info model.gltf\n  limner info   (the built-in demo)");
  return [arguments] { return run_info(*arguments); };
}

}  // namespace limner::app
