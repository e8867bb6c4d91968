// Reading the painterly look's parameters (Pal 2004); documented in docs/painterly.md.
#include "look/painterly_parameters.h"

#include "pigment/paint_library.h"
#include "scene/scene_desc.h"

#include <cmath>
#include <limits>

namespace limner {

namespace {

Vec3f read_axis(const Parameters& params, const std::string& key, const Vec3f& fallback) {
  if (!params.has(key)) {
    params.accept(key);
    return fallback;
  }
  const Json& value = params.get_json(key);
  if (value.is_string()) {
    const std::string name = params.get_choice(key, "y", {"x", "y", "z"});
    if (name == "x") return Vec3f::UnitX();
    if (name == "z") return Vec3f::UnitZ();
    return Vec3f::UnitY();
  }
  if (!value.is_array()) params.fail(key, key + " must be \"x\", \"y\", \"z\" or an array of 3 numbers");
  const Vec3f axis = params.get_vec3(key, fallback);
  if (!(axis.norm() > 1e-6f) || !axis.allFinite()) params.fail(key, key + " must not be the zero vector");
  return axis.normalized();
}

// A number (uniform) or [s, t].
Vec2f read_scale(const Parameters& params, const std::string& key) {
  if (!params.has(key)) {
    params.accept(key);
    return Vec2f::Ones();
  }
  const Json& value = params.get_json(key);
  Vec2f scale = Vec2f::Ones();
  if (value.is_number()) {
    const float uniform = params.get_float(key, 1.0f);
    scale = Vec2f(uniform, uniform);
  } else if (value.is_array()) {
    scale = params.get_vec2(key, scale);
  } else {
    params.fail(key, key + " must be a number or an array of 2 numbers");
  }
  if (!(scale.x() != 0.0f && scale.y() != 0.0f))
    params.fail(key, key + " must not be 0 (a negative value mirrors)");
  return scale;
}

UvProjectionSpec read_uv(const Parameters& params) {
  UvProjectionSpec spec;
  const std::string projection = params.get_choice("projection", "auto", uv_projection_names());
  for (UvProjectionKind kind : {UvProjectionKind::Auto, UvProjectionKind::Mesh, UvProjectionKind::Planar,
                                UvProjectionKind::Cylindrical, UvProjectionKind::Spherical, UvProjectionKind::Box})
    if (uv_projection_name(kind) == projection) spec.kind = kind;
  spec.axis = read_axis(params, "axis", Vec3f::UnitY());
  if (params.has("center")) spec.center = params.get_vec3("center", Vec3f::Zero());
  else params.accept("center");
  spec.transform.scale = read_scale(params, "scale");
  spec.transform.offset = params.get_vec2("offset", Vec2f::Zero());
  spec.transform.rotate_degrees = params.get_float("rotate", 0.0f, -36000.0f, 36000.0f);
  const bool periodic = spec.kind == UvProjectionKind::Cylindrical || spec.kind == UvProjectionKind::Spherical;
  const std::string wrap = params.get_choice("wrap", periodic ? "s" : "none", {"none", "s", "t", "st"});
  spec.wrap_s = wrap == "s" || wrap == "st";
  spec.wrap_t = wrap == "t" || wrap == "st";
  params.finish();
  return spec;
}

EdgeSource read_edge_source(const Parameters& params, const std::string& key) {
  return params.get_choice(key, "lines", {"normal", "lines"}) == "lines" ? EdgeSource::Lines : EdgeSource::Normal;
}

UnderpaintingParameters read_underpainting(const Parameters& params, const Rgb& base_color) {
  UnderpaintingParameters p;
  p.color = params.get_color("color", painterly_underpainting_color_of(base_color));
  p.opacity = params.get_float("opacity", p.opacity, 0.0f, 1.0f);
  p.threshold_degrees = params.get_float("threshold", p.threshold_degrees, 0.0f, 90.0f);
  p.noise_degrees = params.get_float("noise", p.noise_degrees, 0.0f, 90.0f);
  p.noise_scale = params.get_float("noise_scale", p.noise_scale, 1e-6f);
  p.edge = read_edge_source(params, "edge");
  p.edge_width = params.get_float("edge_width", p.edge_width, 0.0f, 1000.0f);
  p.edge_noise = params.get_float("edge_noise", p.edge_noise, 0.0f, 1000.0f);
  params.finish();
  return p;
}

OutlineParameters read_outline(const Parameters& params) {
  OutlineParameters p;
  p.color = params.get_color("color", p.color);
  p.opacity = params.get_float("opacity", p.opacity, 0.0f, 1.0f);
  p.threshold = params.get_float("threshold", p.threshold, 0.0f, 1.0f);
  p.noise = params.get_float("noise", p.noise, 0.0f, 1.0f);
  p.noise_scale = params.get_float("noise_scale", p.noise_scale, 1e-6f);
  p.above_strokes = params.get_bool("above_strokes", p.above_strokes);
  p.source = read_edge_source(params, "source");
  p.width = params.get_float("width", p.width, 0.0f, 1000.0f);
  params.finish();
  return p;
}

StrokeJitter read_jitter(const Parameters& params) {
  StrokeJitter j;
  j.position = params.get_float("position", j.position, 0.0f, 1.0f);
  j.scale = params.get_float("scale", j.scale, 0.0f, 0.95f);
  j.rotation_degrees = params.get_float("rotation", j.rotation_degrees, 0.0f, 180.0f);
  j.color = params.get_float("color", j.color, 0.0f, 1.0f);
  params.finish();
  return j;
}

std::vector<std::shared_ptr<const BrushImage>> read_brushes(const Parameters& params, const std::string& key) {
  static const std::vector<std::string> kDefaults = {"builtin:round", "builtin:flat", "builtin:tapered"};
  const std::filesystem::path directory = params.document() ? params.document()->directory() : std::filesystem::path();
  std::vector<std::shared_ptr<const BrushImage>> brushes;
  if (!params.has(key)) {
    params.accept(key);
    for (const std::string& name : kDefaults) brushes.push_back(find_brush(name, directory, params.location()));
    return brushes;
  }
  const Json& value = params.get_json(key);
  const JsonPointer pointer = params.pointer() / key;
  if (!value.is_array() || value.empty() || value.size() > 16)
    params.fail(key, key + " must be an array of 1 to 16 brushes (\"builtin:NAME\" or image paths)");
  for (size_t i = 0; i < value.size(); ++i) {
    const SourceLocation where = params.document()->locate(pointer / i);
    if (!value[i].is_string())
      throw_input_error(where, key + "[" + std::to_string(i) + "] must be a string (\"builtin:NAME\" or an image path)");
    const std::string reference = value[i].get<std::string>();
    // Checked so that the preview server can confine brush files to the scene's folder.
    if (reference.rfind("builtin:", 0) != 0) params.document()->resolve_file(reference, where);
    brushes.push_back(find_brush(reference, directory, where));
  }
  return brushes;
}

StrokeParameters read_strokes(const Parameters& params) {
  StrokeParameters p;
  p.layers = params.get_int("layers", p.layers, 0, 32);
  p.brushes = read_brushes(params, "brushes");
  p.opacity = params.get_float("opacity", p.opacity, 0.0f, 1.0f);
  p.size = params.get_float("size", p.size, 1e-3f, 4.0f);
  p.rotate_degrees = params.get_float("rotate", p.rotate_degrees, -36000.0f, 36000.0f);
  p.tones = params.get_int("tones", p.tones, 0, 64);
  if (p.tones == 1) params.fail("tones", "tones must be 0 (continuous) or at least 2 light levels, got 1");
  if (auto jitter = params.optional_child("jitter")) p.jitter = read_jitter(*jitter);
  p.noise = params.get_float("noise", p.noise, 0.0f, 4.0f);
  p.noise_scale = params.get_float("noise_scale", p.noise_scale, 1e-6f);
  p.thickness = params.get_float("thickness", p.thickness, 1e-6f, 1000.0f);
  params.finish();
  return p;
}

DepthCueParameters read_depth_cue(const Parameters& params, int layers, const SceneDesc* scene) {
  DepthCueParameters p;
  p.enabled = true;
  p.color = params.get_color("color", p.color);
  const bool absolute = params.get_choice("units", "relative", {"relative", "absolute"}) == "absolute";
  p.near = params.get_float("near", p.near, 0.0f);
  p.far = params.get_float("far", absolute ? p.far : kDefaultDepthCueFar, 0.0f);
  if (!(p.far > p.near)) params.fail("far", "far must be greater than near (" + std::to_string(p.near) + ")");
  if (!absolute) {
    const float size = scene_size(scene);
    p.near *= size;
    p.far *= size;
  }
  p.amount = params.get_float("amount", p.amount, 0.0f, 1.0f);
  p.fewer_strokes = params.get_bool("fewer_strokes", p.fewer_strokes);
  p.far_layers = params.get_int("far_layers", std::min(p.far_layers, layers), 0, std::max(layers, 0));
  params.finish();
  return p;
}

BumpParameters read_bump(const Parameters& params) {
  BumpParameters p;
  p.strength = params.get_float("strength", p.strength, 0.0f, 100.0f);
  params.finish();
  return p;
}

}  // namespace

float scene_size(const SceneDesc* scene) {
  if (!scene) return 1.0f;
  Vec3f lower = Vec3f::Constant(std::numeric_limits<float>::infinity()), upper = -lower;
  for (const ObjectDesc& object : scene->objects) {
    if (!object.mesh || object.mesh->positions.empty()) continue;
    Vec3f mesh_lower, mesh_upper;
    object.mesh->bounds(mesh_lower, mesh_upper);
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3f p((corner & 1) ? mesh_upper.x() : mesh_lower.x(), (corner & 2) ? mesh_upper.y() : mesh_lower.y(),
                    (corner & 4) ? mesh_upper.z() : mesh_lower.z());
      const Vec3f world = transform_point(object.transform, p);
      lower = lower.cwiseMin(world);
      upper = upper.cwiseMax(world);
    }
  }
  const float size = 0.5f * (upper - lower).norm();
  return std::isfinite(size) && size > 0.0f ? size : 1.0f;
}

Rgb painterly_diffuse_color_of(const Rgb& base_color) {
  return base_color + (Rgb(1.0f, 0.95f, 0.85f) - base_color) * 0.45f;
}

Rgb painterly_shadow_color_of(const Rgb& base_color) { return base_color * 0.3f + Rgb(0.01f, 0.015f, 0.05f); }

Rgb painterly_underpainting_color_of(const Rgb& base_color) { return 0.55f * base_color; }

PainterlyParameters read_painterly_parameters(const Parameters& params, const SceneDesc* scene) {
  PainterlyParameters p;
  p.where = params.location();
  p.from_material.base = !params.has("base_color");
  p.from_material.diffuse = !params.has("diffuse_color");
  p.from_material.shadow = !params.has("shadow_color");
  p.base_color = params.get_color("base_color", p.base_color);
  p.diffuse_color = params.get_color("diffuse_color", painterly_diffuse_color_of(p.base_color));
  p.shadow_color = params.get_color("shadow_color", painterly_shadow_color_of(p.base_color));
  p.sides = params.get_choice("sides", "double", {"double", "single"}) == "single" ? PaintedSides::Single
                                                                                   : PaintedSides::Double;
  p.transmission = params.get_float("transmission", p.transmission, 0.0f, 100.0f);
  p.seed = uint32_t(params.get_int("seed", 0, 0));
  p.silhouette_band = params.get_float("silhouette_band", p.silhouette_band, 1e-6f);

  if (auto uv = params.optional_child("uv")) p.uv = read_uv(*uv);
  p.underpainting.color = painterly_underpainting_color_of(p.base_color);
  if (auto underpainting = params.optional_child("underpainting")) {
    p.from_material.underpainting = !underpainting->has("color");
    p.underpainting = read_underpainting(*underpainting, p.base_color);
  }
  if (auto outline = params.optional_child("outline")) p.outline = read_outline(*outline);
  if (auto strokes = params.optional_child("strokes")) {
    p.strokes = read_strokes(*strokes);
  } else {
    const Parameters empty;
    p.strokes = read_strokes(empty);
  }
  if (auto depth_cue = params.optional_child("depth_cue")) p.depth_cue = read_depth_cue(*depth_cue, p.strokes.layers, scene);
  if (auto bump = params.optional_child("bump")) p.bump = read_bump(*bump);

  const bool km = params.get_choice("compositing", "blend", {"blend", "km"}) == "km";
  p.compositing = km ? Compositing::KubelkaMunk : Compositing::Blend;
  const char* paint_keys[] = {"base_paint", "diffuse_paint", "shadow_paint"};
  if (!km) {
    for (const char* key : paint_keys)
      if (params.has(key)) params.fail(key, std::string(key) + " is used only with \"compositing\": \"km\"");
  } else {
    PaintLibrary library;
    if (scene && scene->paints) library.add_scene_paints(*scene->paints);
    const char* defaults[] = {"burnt_umber", "hansa_yellow", "french_ultramarine"};
    Paint* targets[] = {&p.paints.base, &p.paints.diffuse, &p.paints.shadow};
    for (int i = 0; i < 3; ++i) {
      if (params.has(paint_keys[i])) {
        *targets[i] = library.resolve(params, paint_keys[i]);
      } else {
        params.accept(paint_keys[i]);
        *targets[i] = library.resolve(Json(defaults[i]), params.location(), defaults[i]);
      }
    }
  }
  return p;
}

}  // namespace limner
