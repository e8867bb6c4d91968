// Reading the painterly look's parameters (Pal 2004); documented in docs/painterly.md.
#include "look/painterly_parameters.h"

#include "core/parameter_table.h"
#include "pigment/paint_library.h"
#include "scene/scene_desc.h"

#include <cmath>
#include <limits>

namespace limner {

namespace {

using namespace parameter;

const char* edge_source_name(EdgeSource source) { return source == EdgeSource::Lines ? "lines" : "normal"; }

ParameterDocs section_docs(const std::string& heading) { return {"docs/painterly.md", heading, ""}; }

const ParameterTable& uv_table() {
  static const ParameterTable table(
      "painterly:uv", section_docs("`uv`"),
      {
          choice("projection", "auto", uv_projection_names()).prepared()
              .describe("auto (the mesh's UVs, else box), mesh, planar, cylindrical, spherical or box."),
          choice("axis", "y", {"x", "y", "z"}).prepared()
              .describe("The projection's axis in object space: x, y, z or [x, y, z]."),
          derived(vec3("center", Vec3f::Zero())).prepared()
              .describe("The projection's centre in object space; default the bounds' centre."),
          real("scale", 1.0f).slider(0.1, 16, 0.1).prepared().describe("UV scale: a number or [s, t], not 0 (negative mirrors)."),
          vec2("offset", Vec2f::Zero()).prepared().describe("UV offset [s, t]."),
          real("rotate", 0.0f).range(-36000, 36000).slider(-180, 180, 1).prepared().in("degrees")
              .describe("UV rotation in degrees, counter-clockwise about (0, 0)."),
          choice("wrap", "none", {"none", "s", "t", "st"}).default_when("projection", {"cylindrical", "spherical"}, "s")
              .prepared().describe("Which coordinates wrap, so tiles repeat seamlessly: none, s, t or st."),
      });
  return table;
}

const ParameterTable& underpainting_table() {
  static const UnderpaintingParameters d;
  static const ParameterTable table(
      "painterly:underpainting", section_docs("`underpainting`"),
      {
          derived(color("color", d.color)).describe("The underpainting's colour; default 0.55 × base_color."),
          real("opacity", d.opacity).range(0, 1).slider(0, 1, 0.01).describe("The underpainting's opacity; also scales every stroke."),
          real("threshold", d.threshold_degrees).range(0, 90).slider(0, 90, 0.5).in("degrees")
              .describe("Painted where the angle between V and N is below this, in degrees."),
          real("noise", d.noise_degrees).range(0, 90).slider(0, 30, 0.5).in("degrees")
              .describe("The threshold varies by ± this many degrees."),
          real("noise_scale", d.noise_scale).at_least(1e-6).slider(0.01, 1, 0.01).in("fractions of the object's size")
              .describe("Feature size of the threshold's noise, in object sizes."),
          choice("edge", edge_source_name(d.edge), {"normal", "lines"})
              .describe("lines (default): bare beyond the angle only near the silhouette lines; normal: Pal's V·N model."),
          real("edge_width", d.edge_width).range(0, 1000).slider(0, 40, 0.5).in("pixels")
              .describe("edge lines: bare (beyond the angle) only within this many pixels of a silhouette line."),
          real("edge_noise", d.edge_noise).range(0, 1000).slider(0, 20, 0.5).in("pixels")
              .describe("edge lines: that width varies by ± this many pixels."),
      });
  return table;
}

const ParameterTable& outline_table() {
  static const OutlineParameters d;
  static const ParameterTable table(
      "painterly:outline", section_docs("`outline`"),
      {
          color("color", d.color).describe("The outline's colour."),
          real("opacity", d.opacity).range(0, 1).slider(0, 1, 0.01).describe("The outline's opacity; 0 turns it off."),
          real("threshold", d.threshold).range(0, 1).slider(0, 1, 0.01)
              .describe("Drawn where V·N < threshold + noise: larger is thicker."),
          real("noise", d.noise).range(0, 1).slider(0, 1, 0.01).describe("The threshold varies by ± this, so the line breaks."),
          real("noise_scale", d.noise_scale).at_least(1e-6).slider(0.01, 1, 0.01).in("fractions of the object's size")
              .describe("Feature size of the outline's noise, in object sizes."),
          boolean("above_strokes", d.above_strokes)
              .describe("Paint the outline over the strokes instead of under them (blend only)."),
          choice("source", edge_source_name(d.source), {"normal", "lines"})
              .describe("lines (default): the silhouette lines drawn as noisy strokes; normal: Pal's V·N band."),
          real("width", d.width).range(0, 1000).slider(0, 20, 0.1).in("pixels")
              .describe("source lines: the strokes' mean width in pixels."),
      });
  return table;
}

const ParameterTable& jitter_table() {
  static const StrokeJitter d;
  static const ParameterTable table(
      "painterly:strokes.jitter", {"docs/painterly.md", "`strokes`", "jitter."},
      {
          real("position", d.position).range(0, 1).slider(0, 1, 0.01).in("tiles")
              .describe("Of a tile: 1 puts a stroke's centre anywhere in its tile."),
          real("scale", d.scale).range(0, 0.95).slider(0, 0.95, 0.01).describe("A stroke's size varies by × (1 ± this)."),
          real("rotation", d.rotation_degrees).range(0, 180).slider(0, 180, 1).in("degrees")
              .describe("A stroke's angle varies by ± this many degrees."),
          real("color", d.color).range(0, 1).slider(0, 1, 0.01)
              .describe("A stroke's colour varies by × (1 ± this), 70% value, 30% hue."),
      });
  return table;
}

const std::vector<std::string>& default_brushes() {
  static const std::vector<std::string> names = {"builtin:round", "builtin:flat", "builtin:tapered"};
  return names;
}

const ParameterTable& strokes_table() {
  static const StrokeParameters d;
  static const ParameterTable table(
      "painterly:strokes", section_docs("`strokes`"),
      {
          integer("layers", d.layers).range(0, 32).slider(0, 8, 1).describe("Stroke layers N; layer k tiles texture space k×k times."),
          raw("brushes", default_brushes())
              .describe("1 to 16 brushes (builtin:NAME or image paths); each tile picks one at random."),
          real("opacity", d.opacity).range(0, 1).slider(0, 1, 0.01).describe("The strokes' opacity."),
          real("size", d.size).range(1e-3, 4).slider(0.1, 4, 0.05).in("tiles").describe("A stroke's brush-image width, in tiles."),
          real("rotate", d.rotate_degrees).range(-36000, 36000).slider(-180, 180, 1).in("degrees")
              .describe("The strokes' direction in UV space, degrees from +s towards +t."),
          integer("tones", d.tones).range(0, 64).slider(0, 16, 1)
              .describe("Light levels per stroke; 0 is continuous (1 is not allowed)."),
          object("jitter").describe("Random variation of each stroke."),
          real("noise", d.noise).range(0, 4).slider(0, 1, 0.01).in("tiles")
              .describe("How far noise moves the tile coordinates, in tiles."),
          real("noise_scale", d.noise_scale).at_least(1e-6).slider(0.01, 2, 0.01).in("fractions of the object's size")
              .describe("Feature size of the tile noise, in object sizes."),
          real("thickness", d.thickness).range(1e-6, 1000).slider(0.1, 4, 0.05)
              .describe("km: the paint thickness of a fully opaque stroke."),
      });
  return table;
}

const ParameterTable& depth_cue_table() {
  static const DepthCueParameters d;
  static const ParameterTable table(
      "painterly:depth_cue", section_docs("`depth_cue`"),
      {
          color("color", d.color).describe("The atmosphere's colour."),
          choice("units", "relative", {"relative", "absolute"})
              .describe("relative: near and far are fractions of the scene's size; absolute: world units."),
          real("near", d.near).at_least(0).slider(0, 10, 0.05).in("fractions of the scene's size")
              .describe("Distance from the eye where the shift starts, in scene sizes (or units)."),
          real("far", kDefaultDepthCueFar).default_when("units", {"absolute"}, json_number(d.far)).at_least(0)
              .slider(0, 20, 0.05).in("fractions of the scene's size")
              .describe("Distance from the eye where the shift is full; greater than near."),
          real("amount", d.amount).range(0, 1).slider(0, 1, 0.01).describe("The full shift."),
          boolean("fewer_strokes", d.fewer_strokes).describe("Fade the finest stroke layers with distance."),
          derived(integer("far_layers", d.far_layers)).at_least(0).slider(0, 8, 1)
              .describe("Stroke layers left at far: default 1 (at most strokes.layers)."),
      });
  return table;
}

const ParameterTable& bump_table() {
  static const BumpParameters d;
  static const ParameterTable table(
      "painterly:bump", section_docs("`bump`"),
      {
          real("strength", d.strength).range(0, 100).slider(0, 0.2, 0.001)
              .describe("How far a unit change of paint per finest tile tilts the normal; 0 is off."),
      });
  return table;
}

const char* const kPaintKeys[] = {"base_paint", "diffuse_paint", "shadow_paint"};
const char* const kDefaultPaints[] = {"burnt_umber", "hansa_yellow", "french_ultramarine"};

const ParameterTable& style_table() {
  static const PainterlyParameters d;
  static const ParameterTable table(
      "painterly:", section_docs("Top level of the style"),
      {
          color("base_color", d.base_color).describe("Layer 0 (the thesis' Cs) and the strokes' mid-tone."),
          derived(color("diffuse_color", d.diffuse_color)).describe("The strokes' colour in full light."),
          derived(color("shadow_color", d.shadow_color)).describe("The strokes' colour in no light."),
          choice("sides", "double", {"double", "single"})
              .describe("double: paint back faces with the flipped normal; single: not at all."),
          real("transmission", d.transmission).range(0, 100).slider(0, 4, 0.01)
              .describe("Scale of the light from behind a thin surface."),
          integer("seed", int(d.seed)).at_least(0).slider(0, 100, 1).describe("Another set of strokes and noise."),
          real("silhouette_band", d.silhouette_band).at_least(1e-6).slider(0.01, 2, 0.01).in("fractions of the object's size")
              .describe("The bare rim and the outline only this close to a silhouette, in object sizes."),
          object("uv").prepared().describe("How texture coordinates are made for the strokes."),
          object("underpainting").describe("The underpainting, which stops short of the silhouette."),
          object("outline").describe("A broken outline: the silhouette lines as noisy strokes, or where V·N is below a threshold."),
          object("strokes").describe("The layers of tiled, jittered brush strokes."),
          object("depth_cue").describe("Atmospheric perspective: colours shift toward the atmosphere with distance."),
          object("bump").describe("A bump from the overpainting's paint."),
          choice("compositing", "blend", {"blend", "km"})
              .describe("How stroke layers are painted: blend, or km (Kubelka–Munk pigments)."),
          paint(kPaintKeys[0], kDefaultPaints[0]).when("compositing", {"km"}).describe("km only: the strokes' mid-tone pigment."),
          paint(kPaintKeys[1], kDefaultPaints[1]).when("compositing", {"km"})
              .describe("km only: the strokes' pigment in full light."),
          paint(kPaintKeys[2], kDefaultPaints[2]).when("compositing", {"km"})
              .describe("km only: the strokes' pigment in no light."),
      });
  return table;
}


Vec3f read_axis(const Parameters& params, const std::string& key, const Vec3f& fallback) {
  if (!params.has(key)) {
    params.accept(key);
    return fallback;
  }
  const Json& value = params.get_json(key);
  if (value.is_string()) {
    const std::string name = read_choice(params, uv_table()[key]);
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
    const float uniform = read_float(params, uv_table()[key]);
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
  const ParameterTable& keys = uv_table();
  const std::string projection = read_choice(params, keys["projection"]);
  for (UvProjectionKind kind : {UvProjectionKind::Auto, UvProjectionKind::Mesh, UvProjectionKind::Planar,
                                UvProjectionKind::Cylindrical, UvProjectionKind::Spherical, UvProjectionKind::Box})
    if (uv_projection_name(kind) == projection) spec.kind = kind;
  spec.axis = read_axis(params, "axis", Vec3f::UnitY());
  if (params.has("center")) spec.center = params.get_vec3("center", Vec3f::Zero());
  else params.accept("center");
  spec.transform.scale = read_scale(params, "scale");
  spec.transform.offset = read_vec2(params, keys["offset"]);
  spec.transform.rotate_degrees = read_float(params, keys["rotate"]);
  const std::string wrap = read_choice(params, keys["wrap"], {{"projection", projection}});
  spec.wrap_s = wrap == "s" || wrap == "st";
  spec.wrap_t = wrap == "t" || wrap == "st";
  params.finish();
  return spec;
}

EdgeSource read_edge_source(const Parameters& params, const ParameterSpec& spec) {
  return read_choice(params, spec) == edge_source_name(EdgeSource::Lines) ? EdgeSource::Lines : EdgeSource::Normal;
}

UnderpaintingParameters read_underpainting(const Parameters& params, const Rgb& base_color) {
  UnderpaintingParameters p;
  const ParameterTable& keys = underpainting_table();
  p.color = read_color(params, keys["color"], painterly_underpainting_color_of(base_color));
  p.opacity = read_float(params, keys["opacity"]);
  p.threshold_degrees = read_float(params, keys["threshold"]);
  p.noise_degrees = read_float(params, keys["noise"]);
  p.noise_scale = read_float(params, keys["noise_scale"]);
  p.edge = read_edge_source(params, keys["edge"]);
  p.edge_width = read_float(params, keys["edge_width"]);
  p.edge_noise = read_float(params, keys["edge_noise"]);
  params.finish();
  return p;
}

OutlineParameters read_outline(const Parameters& params) {
  OutlineParameters p;
  const ParameterTable& keys = outline_table();
  p.color = read_color(params, keys["color"]);
  p.opacity = read_float(params, keys["opacity"]);
  p.threshold = read_float(params, keys["threshold"]);
  p.noise = read_float(params, keys["noise"]);
  p.noise_scale = read_float(params, keys["noise_scale"]);
  p.above_strokes = read_bool(params, keys["above_strokes"]);
  p.source = read_edge_source(params, keys["source"]);
  p.width = read_float(params, keys["width"]);
  params.finish();
  return p;
}

StrokeJitter read_jitter(const Parameters& params) {
  StrokeJitter j;
  const ParameterTable& keys = jitter_table();
  j.position = read_float(params, keys["position"]);
  j.scale = read_float(params, keys["scale"]);
  j.rotation_degrees = read_float(params, keys["rotation"]);
  j.color = read_float(params, keys["color"]);
  params.finish();
  return j;
}

std::vector<std::shared_ptr<const BrushImage>> read_brushes(const Parameters& params, const std::string& key,
                                                          PreparationCache* cache) {
  const std::filesystem::path directory = params.document() ? params.document()->directory() : std::filesystem::path();
  std::vector<std::shared_ptr<const BrushImage>> brushes;
  if (!params.has(key)) {
    params.accept(key);
    for (const std::string& name : default_brushes()) brushes.push_back(find_brush(name, directory, params.location(), cache));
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
    brushes.push_back(find_brush(reference, directory, where, cache));
  }
  return brushes;
}

StrokeParameters read_strokes(const Parameters& params, PreparationCache* cache) {
  StrokeParameters p;
  const ParameterTable& keys = strokes_table();
  p.layers = read_int(params, keys["layers"]);
  p.brushes = read_brushes(params, "brushes", cache);
  p.opacity = read_float(params, keys["opacity"]);
  p.size = read_float(params, keys["size"]);
  p.rotate_degrees = read_float(params, keys["rotate"]);
  p.tones = read_int(params, keys["tones"]);
  if (p.tones == 1) params.fail("tones", "tones must be 0 (continuous) or at least 2 light levels, got 1");
  if (auto jitter = params.optional_child("jitter")) p.jitter = read_jitter(*jitter);
  p.noise = read_float(params, keys["noise"]);
  p.noise_scale = read_float(params, keys["noise_scale"]);
  p.thickness = read_float(params, keys["thickness"]);
  params.finish();
  return p;
}

DepthCueParameters read_depth_cue(const Parameters& params, int layers, const SceneDesc* scene) {
  DepthCueParameters p;
  p.enabled = true;
  const ParameterTable& keys = depth_cue_table();
  p.color = read_color(params, keys["color"]);
  const std::string units = read_choice(params, keys["units"]);
  const bool absolute = units == "absolute";
  p.near = read_float(params, keys["near"]);
  p.far = read_float(params, keys["far"], {{"units", units}});
  if (!(p.far > p.near)) params.fail("far", "far must be greater than near (" + std::to_string(p.near) + ")");
  if (!absolute) {
    const float size = scene_size(scene);
    p.near *= size;
    p.far *= size;
  }
  p.amount = read_float(params, keys["amount"]);
  p.fewer_strokes = read_bool(params, keys["fewer_strokes"]);
  p.far_layers = read_int(params, keys["far_layers"], std::min(p.far_layers, layers), std::max(layers, 0));
  params.finish();
  return p;
}

BumpParameters read_bump(const Parameters& params) {
  BumpParameters p;
  p.strength = read_float(params, bump_table()["strength"]);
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

PainterlyParameters read_painterly_parameters(const Parameters& params, const SceneDesc* scene, PreparationCache* cache) {
  PainterlyParameters p;
  p.where = params.location();
  p.from_material.base = !params.has("base_color");
  p.from_material.diffuse = !params.has("diffuse_color");
  p.from_material.shadow = !params.has("shadow_color");
  const ParameterTable& keys = style_table();
  p.base_color = read_color(params, keys["base_color"]);
  p.diffuse_color = read_color(params, keys["diffuse_color"], painterly_diffuse_color_of(p.base_color));
  p.shadow_color = read_color(params, keys["shadow_color"], painterly_shadow_color_of(p.base_color));
  p.sides = read_choice(params, keys["sides"]) == "single" ? PaintedSides::Single : PaintedSides::Double;
  p.transmission = read_float(params, keys["transmission"]);
  p.seed = uint32_t(read_int(params, keys["seed"]));
  p.silhouette_band = read_float(params, keys["silhouette_band"]);

  if (auto uv = params.optional_child("uv")) p.uv = read_uv(*uv);
  p.underpainting.color = painterly_underpainting_color_of(p.base_color);
  if (auto underpainting = params.optional_child("underpainting")) {
    p.from_material.underpainting = !underpainting->has("color");
    p.underpainting = read_underpainting(*underpainting, p.base_color);
  }
  if (auto outline = params.optional_child("outline")) p.outline = read_outline(*outline);
  if (auto strokes = params.optional_child("strokes")) {
    p.strokes = read_strokes(*strokes, cache);
  } else {
    const Parameters empty;
    p.strokes = read_strokes(empty, cache);
  }
  if (auto depth_cue = params.optional_child("depth_cue")) p.depth_cue = read_depth_cue(*depth_cue, p.strokes.layers, scene);
  if (auto bump = params.optional_child("bump")) p.bump = read_bump(*bump);

  const bool km = read_choice(params, keys["compositing"]) == "km";
  p.compositing = km ? Compositing::KubelkaMunk : Compositing::Blend;
  const char* const* paint_keys = kPaintKeys;
  if (!km) {
    for (const char* key : kPaintKeys)
      if (params.has(key)) params.fail(key, std::string(key) + " is used only with \"compositing\": \"km\"");
  } else {
    PaintLibrary library;
    if (scene && scene->paints) library.add_scene_paints(*scene->paints);
    Paint* targets[] = {&p.paints.base, &p.paints.diffuse, &p.paints.shadow};
    for (int i = 0; i < 3; ++i) {
      const std::string fallback = keys[paint_keys[i]].fallback.get<std::string>();
      if (params.has(paint_keys[i])) {
        *targets[i] = library.resolve(params, paint_keys[i]);
      } else {
        params.accept(paint_keys[i]);
        *targets[i] = library.resolve(Json(fallback), params.location(), fallback);
      }
    }
  }
  return p;
}

}  // namespace limner

namespace limner {

std::vector<ParameterTable> painterly_parameter_tables() {
  return {style_table(), uv_table(), underpainting_table(), outline_table(), strokes_table(), jitter_table(),
          depth_cue_table(), bump_table()};
}

}  // namespace limner
