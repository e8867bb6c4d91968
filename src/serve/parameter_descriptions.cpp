#include "serve/parameter_descriptions.h"

#include "look/layer_effects.h"

#include <map>

namespace limner {

namespace {

// A table row under construction: D("render.spp", "…").slider(1, 256, 1).
struct Row {
  std::string pattern;
  ParameterDescription value;

  Row(std::string pattern_, std::string description) : pattern(std::move(pattern_)) {
    value.description = std::move(description);
  }
  Row&& slider(double low, double high, double step) && {
    value.slider_min = low;
    value.slider_max = high;
    value.step = step;
    return std::move(*this);
  }
  Row&& type(std::string name, std::string fallback = {}) && {
    value.type = std::move(name);
    value.fallback = std::move(fallback);
    return std::move(*this);
  }
  Row&& choices(std::vector<std::string> names) && {
    value.choices = std::move(names);
    return std::move(*this);
  }
  Row&& geometry() && {
    value.geometry = true;
    return std::move(*this);
  }
};
using D = Row;

// The keys every style has, with its look's name in front.
std::vector<Row> look_rows() {
  std::vector<Row> rows;
  for (const char* look : {"phong", "watercolor", "painterly", "lines"})
    rows.push_back(D(std::string(look) + ":look",
                     "The look that paints the objects of this style: phong, watercolor, painterly or lines."));
  return rows;
}

std::vector<Row> scene_rows() {
  return {
      // render (docs/scene-format.md § render)
      D("render.width", "Image width in pixels.").slider(16, 2048, 1),
      D("render.height", "Image height in pixels.").slider(16, 2048, 1),
      D("render.spp", "Samples per pixel: stratified, jittered, seeded by seed, pixel, sample and frame.").slider(1, 256, 1),
      D("render.adaptive", "Adaptive antialiasing: spp/16 samples everywhere first, all spp only where the image needs them (edges, creases, contrast)."),
      D("render.adaptive_threshold", "Adaptive antialiasing: the linear colour or alpha difference between neighbouring pixels above which a pixel gets every sample; 0 refines every pixel that differs at all.").slider(0, 0.2, 0.005),
      D("render.dicing_rate", "Subdivision by screen size: an object is subdivided no further than where its triangle edges come to about this many pixels (up to its own subdivision level); 0 takes every level as asked.").slider(0, 8, 0.25).geometry(),
      D("render.seed", "Changes every sample position; the same seed gives the same bytes.").slider(0, 100, 1),
      D("render.paper", "The canvas every look paints on: a colour, or {color, grain, relief} (docs/watercolor.md § Paper)."),
      D("render.paper.color", "The paper's colour: the watercolor's paper, the painter's ground."),
      D("render.paper.grain", "The paper's grain, a height field fixed to the image (it does not move with the camera)."),
      D("render.paper.grain.size", "Procedural grain: feature size in pixels of the scene's image size.").slider(0.5, 32, 0.25),
      D("render.paper.grain.size_mm", "Procedural grain: feature size in millimetres on the printed sheet (with dpi)."),
      D("render.paper.grain.dpi", "The print resolution size_mm is measured at, in dots per inch."),
      D("render.paper.grain.seed", "Another sheet of the same grain.").slider(0, 31, 1),
      D("render.paper.grain.octaves", "Noise octaves of the grain, each half the size of the previous.").slider(1, 8, 1),
      D("render.paper.grain.image", "A grey image tiled over the pixels as the grain's height, instead of noise."),
      D("render.paper.relief", "The paper's own shading: its grain lit by a light of its own."),
      D("render.paper.relief.strength", "How strongly the grain's relief shades the paper; 0 is flat.").slider(0, 1, 0.01),
      D("render.paper.relief.azimuth", "The relief light's direction in the image, degrees from +x toward up.")
          .slider(-180, 180, 1),
      D("render.paper.relief.elevation", "The relief light's height above the sheet, in degrees.").slider(1, 90, 1),
      D("render.effects", "The watercolor's media effects, paper grain and relief; off gives Lum & Ma's look exactly."),
      D("render.background", "The colour behind every object (the paper by default), opaque or as the PNG/TIFF colour where A = 0."),
      D("render.background_alpha", "1 puts the background (the paper) behind everything, 0 leaves it transparent; default 1 for painted looks.")
          .slider(0, 1, 0.01),
      D("render.filter", "Pixel filter, tent or box, sampled by importance so every sample has weight 1."),
      D("render.filter_radius", "The pixel filter's half-width in pixels.").slider(0.05, 4, 0.05),
      // camera
      D("camera", "The camera: an object, or an imported file's camera by name or index, or \"auto\"; without it "
                  "the first file camera, else the automatic framing.").type("object"),
      D("camera.type", "Perspective or orthographic projection."),
      D("camera.fov", "Perspective: the vertical field of view in degrees.").slider(5, 120, 0.5),
      D("camera.height", "Orthographic: the visible world height; the width follows the image's aspect.")
          .slider(0.1, 20, 0.1),
      D("camera.position", "The eye, in world space."),
      D("camera.look_at", "The point the camera looks at."),
      D("camera.up", "The image's up direction; must not be parallel to the view."),
      D("camera.name", "A name for the camera, shown by limner info."),
      // lights
      D("lights[].type", "Directional, point, spot or ambient."),
      D("lights[].name", "A name for the light, shown by limner info."),
      D("lights[].color", "The light's colour."),
      D("lights[].intensity", "A scale factor; point and spot lights fall off as 1/d².").slider(0, 4, 0.01),
      D("lights[].shadows", "Trace shadow rays for this light."),
      D("lights[].direction", "Directional and spot: the way the light travels."),
      D("lights[].position", "Point and spot: where the light is, in world space."),
      D("lights[].outer_cone", "Spot: the half-angle in degrees beyond which there is no light.").slider(0, 90, 0.5),
      D("lights[].inner_cone", "Spot: the half-angle in degrees of full intensity, falling off smoothly to outer_cone.")
          .slider(0, 90, 0.5),
      // objects
      D("objects[].mesh", "builtin:NAME (teapot, sphere, torus, cylinder, plane, cube, cup) or a mesh file path.")
          .geometry(),
      D("objects[].name", "A name for the object; the mesh's by default."),
      D("objects[].style", "The key of styles that paints this object; empty: the default look."),
      D("objects[].subdivision", "Loop subdivision level, vertices on the limit surface.").slider(0, 4, 1).geometry(),
      D("objects[].transform", "Scale, then rotate (X, Y, Z, degrees), then translate; or a 4×4 matrix of four rows.")
          .type("object"),
      D("objects[].transform.translate", "Translation in world units."),
      D("objects[].transform.rotate", "Rotation in degrees about X, then Y, then Z (Blender's XYZ Euler)."),
      D("objects[].transform.scale", "Scale: one number for all axes or [x, y, z]; not zero.")
          .type("number", "1")
          .slider(0.1, 4, 0.01),
      // paints, import
      D("paints", "Named paints for Kubelka–Munk layers, read in file order; layers refer to them by name."),
      D("paints.*", "A scene paint: a built-in name, {K, S} or {over_white, over_black}.").type("paint"),
      D("import", "A glTF or mesh file, or an array of them, whose meshes, cameras and lights join the scene.")
          .geometry(),
      D("import[].file", "The glTF or mesh file of this import entry.").geometry(),
      D("import[].style", "The style of every object of the file (an assign entry or its own may replace it)."),
      D("import[].subdivision", "Loop subdivision level of every object of the file.").slider(0, 4, 1).geometry(),
      D("import[].transform", "Applied to every object of the file after its own node transforms.").type("object"),
      D("import[].transform.translate", "Translation in world units."),
      D("import[].transform.rotate", "Rotation in degrees about X, then Y, then Z (Blender's XYZ Euler)."),
      D("import[].transform.scale", "Scale: one number for all axes or [x, y, z]; not zero.").type("number", "1"),
      // assign (docs/scene-format.md § Styles for imported objects)
      D("assign", "Styles, subdivision and transforms for objects chosen by name or material, in order."),
      D("assign[].objects", "Object names or globs (Helmet*) this entry is for.").type("json"),
      D("assign[].material", "Material names or globs this entry is for.").type("json"),
      D("assign[].style", "The style the chosen objects get."),
      D("assign[].subdivision", "The chosen objects' Loop subdivision level.").slider(0, 4, 1).geometry(),
      D("assign[].transform", "Applied after the chosen objects' own transforms.").type("object"),
      D("assign[].transform.translate", "Translation in world units."),
      D("assign[].transform.rotate", "Rotation in degrees about X, then Y, then Z (Blender's XYZ Euler)."),
      D("assign[].transform.scale", "Scale: one number for all axes or [x, y, z]; not zero.").type("number", "1"),
      // animation (docs/animation.md)
      D("animation.frames", "The shot's first and last frame, [first, last]; the first is what a still shows.")
          .type("json", "[1, 1]"),
      D("animation.fps", "Frames per second: the video's rate and the rate glTF animations are sampled at.")
          .slider(1, 60, 1),
      D("animation.sample_pattern", "fixed: the same sample positions every frame; per_frame: the frame seeds them too."),
      D("animation.clip", "Which animation of an imported glTF plays: its name, its index, or \"all\"; by default all "
                          "of them if they move different nodes, else the first.").type("json"),
      D("animation.tracks[].path", "The --set path the track animates, e.g. objects.0.transform.rotate."),
      D("animation.tracks[].interpolation", "Between keys: linear, step or smooth."),
      D("animation.tracks[].keys", "[[frame, value], …] with frames increasing.").type("json"),
  };
}

std::vector<Row> phong_rows() {
  return {
      D("phong:diffuse_color", "The diffuse colour, also lit by ambient lights."),
      D("phong:specular_color", "The colour of the highlight."),
      D("phong:k_ambient", "Scales ambient lights.").slider(0, 2, 0.01),
      D("phong:k_diffuse", "Scales the diffuse term N·L.").slider(0, 2, 0.01),
      D("phong:k_specular", "Scales the highlight (R·V)^shininess.").slider(0, 2, 0.01),
      D("phong:shininess", "The Phong exponent n: larger is a smaller, sharper highlight.").slider(1, 200, 1),
      D("phong:two_sided", "Shade back faces with the flipped normal (the inside of a cup)."),
  };
}

// docs/watercolor.md § Reference: every key. The LIC texture cache is keyed
// by follow, noise, gain_before, kernel, length and step (look/
// surface_preparation.h), the surface by the orientation options.
std::vector<Row> watercolor_rows() {
  const std::string layer = "watercolor:layers[].";
  const std::string texture = layer + "texture.";
  std::vector<Row> rows = {
      D("watercolor:two_sided", "Paint back faces with the flipped normal; off leaves them bare paper."),
      D("watercolor:orientation", "How principal directions are oriented and smoothed on each surface.").geometry(),
      D("watercolor:orientation.seeds", "Breadth-first searches per connected piece of the surface.")
          .slider(1, 64, 1)
          .geometry(),
      D("watercolor:orientation.smoothing_passes", "Neighbour-averaging passes after orientation.")
          .slider(0, 32, 1)
          .geometry(),
      D("watercolor:orientation.seed", "Picks the random seed vertices of the orientation.").slider(0, 100, 1).geometry(),
      D("watercolor:orientation.umbilic_anisotropy", "Anisotropy at or below which a direction is unreliable.")
          .slider(0, 1, 0.01)
          .geometry(),
      D("watercolor:orientation.reliable_anisotropy", "Anisotropy at or above which a direction is fully reliable.")
          .slider(0, 1, 0.01)
          .geometry(),
      D("watercolor:orientation.fill_passes", "Relaxation passes over the filled (unreliable) vertices.")
          .slider(0, 64, 1)
          .geometry(),
      D(layer + "kind", "diffuse (lit paint, bare in the highlight), unlit (paint where no light arrives) or brush."),
      D(layer + "lighting", "Brush layers: the thickness formula to use, unlit or diffuse."),
      D(layer + "paint", "The layer's pigment: from_material (the object's colour made into paint), a built-in or scene paint, {K, S} or {over_white, over_black}.")
          .type("paint"),
      D(layer + "k_diffuse", "Diffuse lighting: the thickness scale.").slider(0, 2, 0.01),
      D(layer + "k_specular", "Diffuse lighting: how much of the highlight is left unpainted.").slider(0, 1, 0.01),
      D(layer + "shininess", "Diffuse lighting: the exponent n of (V·R)ⁿ, the size of the bare highlight.")
          .slider(0, 100, 0.5),
      D(layer + "minimal_mixing", "Diffuse lighting: also scale by L·N, so the layer fades where the next takes over."),
      D(layer + "k_ambient", "Unlit lighting: the thickness scale.").slider(0, 3, 0.01),
      D(layer + "thickness_gain", "Gain and bias on the lighting term: a gain above ½ makes the transition abrupt."),
      D(layer + "thickness_gain.gain", "Above ½ sharpens the light-to-shade transition, below ½ softens it.")
          .slider(0, 1, 0.01),
      D(layer + "thickness_gain.bias", "Below ½ keeps thin paint out of the light, above ½ spreads it.")
          .slider(0, 1, 0.01),
      D(layer + "edge_softening", "Thins the paint toward the silhouette, so the object softens into the paper."),
      D(layer + "edge_softening.amount", "How much paint is removed at the silhouette.").slider(0, 1, 0.01),
      D(layer + "edge_softening.power", "Larger keeps the thinning closer to the silhouette.").slider(0.1, 10, 0.1),
      D(layer + "texture", "The layer's texture: noise smeared by LIC along a principal curvature direction.")
          .geometry(),
      D(texture + "noise_scale", "Noise feature size, in object sizes (or object units with units absolute).").slider(0.005, 0.5, 0.005).geometry(),
      D(texture + "octaves", "Noise octaves, each half the size and amplitude of the previous.")
          .slider(1, 8, 1)
          .geometry(),
      D(texture + "seed", "Picks independent noise; layers default to their index.").slider(0, 100, 1).geometry(),
      D(texture + "gain_before", "Gain and bias on the noise before LIC: a high gain sharpens it into strokes.")
          .geometry(),
      D(texture + "gain_before.gain", "Gain on the noise before LIC: above ½ sharpens it into strokes.")
          .slider(0, 1, 0.01)
          .geometry(),
      D(texture + "gain_before.bias", "Bias on the noise before LIC: above ½ more paint, below ½ less.")
          .slider(0, 1, 0.01)
          .geometry(),
      D(texture + "follow", "The principal direction the streaks follow: max (k1, around a cylinder) or min (k2, along it).")
          .geometry(),
      D(texture + "units", "relative: noise_scale, length and step are fractions of the object's size (half its bounding-box diagonal); absolute: object units.")
          .geometry(),
      D(texture + "length", "LIC kernel length: arc length in object sizes (or units), half each way.").slider(0.01, 2, 0.01).geometry(),
      D(texture + "step", "Arc length between LIC samples, in the texture's units; 0 is automatic.").slider(0, 0.05, 0.001).geometry(),
      D(texture + "kernel", "The LIC kernel: hann or box.").geometry(),
      D(texture + "gain_after", "Gain and bias on the LIC value, which gives back contrast LIC averaged away."),
      D(texture + "gain_after.gain", "Gain on the LIC value: above ½ more contrast.").slider(0, 1, 0.01),
      D(texture + "gain_after.bias", "Bias on the LIC value: above ½ thicker paint, below ½ thinner.").slider(0, 1, 0.01),
      D(texture + "strength", "0 is untextured; thickness × (1 − s + 2·s·t) changes contrast, not amount.")
          .slider(0, 1, 0.01),
      D(texture + "method", "fast: Fast LIC at the vertices during preparation; exact: LIC per shading point.")
          .geometry(),
  };
  // The media effects (look/layer_effects.h), for the whole style and per layer.
  rows.push_back(D("watercolor:effects", "The media effects of every layer (docs/watercolor.md § Paper and media)."));
  rows.push_back(D(layer + "effects", "This layer's media effects, over the style's effects key by key."));
  for (const std::string& prefix : {std::string("watercolor:effects."), layer + "effects."}) {
    rows.push_back(D(prefix + "turbulence", "Pigment density varying with object-space noise: thickness × (1 ± this).")
                       .slider(0, 1, 0.01));
    rows.push_back(D(prefix + "turbulence_scale", "The turbulence noise's feature size, in the layer texture's units: default 0.44 object sizes (0.6 with units absolute), also for 0.")
                       .slider(0.01, 4, 0.01));
    rows.push_back(D(prefix + "granulation", "Pigment settling in the paper's valleys, times the paint's granulation.")
                       .slider(0, 2, 0.01));
    rows.push_back(D(prefix + "edge_darkening", "Pigment carried to where the wash ends: thickness × (1 + this) at the edge.")
                       .slider(0, 2, 0.01));
    rows.push_back(D(prefix + "edge_width", "How far into the wash its edge darkens, in pixels.").slider(0.5, 16, 0.5));
    rows.push_back(D(prefix + "edge_threshold", "The thickness below which the wash has ended.").slider(0, 0.3, 0.005));
    rows.push_back(D(prefix + "dry_brush", "Paper peaks left bare where the layer is thin; 0 is off.").slider(0, 1, 0.01));
    rows.push_back(D(prefix + "dry_brush_threshold", "The thickness below which dry brush leaves paper.")
                       .slider(0.01, 1, 0.01));
    rows.push_back(D(prefix + "bleeding", "Wet-in-wet: how much pigment spreads to its neighbours; 0 is off.")
                       .slider(0, 1, 0.01));
    rows.push_back(D(prefix + "bleeding_radius", "How far pigment bleeds, in pixels.").slider(1, 32, 0.5));
    rows.push_back(D(prefix + "bleeding_depth", "The depth step, relative to the distance, that stops bleeding.")
                       .slider(0, 0.2, 0.005));
    rows.push_back(D(prefix + "wobble", "Wash boundaries displaced by up to this many pixels; 0 is off.").slider(0, 8, 0.1));
    rows.push_back(D(prefix + "wobble_scale", "The wobble's feature size in pixels.").slider(4, 200, 1));
    rows.push_back(D(prefix + "overlap", "The wash runs over a neighbouring object's paint with this × its thickness; 0 is off.")
                       .slider(0, 2, 0.01));
    rows.push_back(D(prefix + "overlap_width", "How far past the object's boundary the wash runs, in pixels.")
                       .slider(0.5, 16, 0.5));
    rows.push_back(D(prefix + "control", "Art direction: effect strengths scaled per point by vertex colours or a texture."));
    rows.push_back(D(prefix + "control.from", "\"vertex_colors\" (COLOR_0) or an image file, looked up at the UVs."));
    for (const char* channel : {"r", "g", "b", "a"})
      rows.push_back(D(prefix + "control." + channel, "The effect this channel scales: 0 turns it off there, 1 leaves it.")
                         .choices(std::vector<std::string>(kControlledEffectNames.begin(), kControlledEffectNames.end())));
  }
  return rows;
}

// docs/painterly.md § Reference: every key. UVs are projected per object in
// prepare(), so every uv key is a geometry key.
std::vector<Row> painterly_rows() {
  return {
      D("painterly:base_color", "Layer 0 (the thesis' Cs) and the strokes' mid-tone."),
      D("painterly:diffuse_color", "The strokes' colour in full light."),
      D("painterly:shadow_color", "The strokes' colour in no light."),
      D("painterly:sides", "double: paint back faces with the flipped normal; single: not at all."),
      D("painterly:transmission", "Scale of the light from behind a thin surface.").slider(0, 4, 0.01),
      D("painterly:seed", "Another set of strokes and noise.").slider(0, 100, 1),
      D("painterly:silhouette_band", "The bare rim and the outline only this close to a silhouette, in object sizes.")
          .slider(0.01, 2, 0.01),
      D("painterly:compositing", "How stroke layers are painted: blend, or km (Kubelka–Munk pigments)."),
      D("painterly:base_paint", "km only: the strokes' mid-tone pigment.").type("paint", "\"burnt_umber\""),
      D("painterly:diffuse_paint", "km only: the strokes' pigment in full light.").type("paint", "\"hansa_yellow\""),
      D("painterly:shadow_paint", "km only: the strokes' pigment in no light.").type("paint", "\"french_ultramarine\""),
      D("painterly:uv", "How texture coordinates are made for the strokes.").geometry(),
      D("painterly:uv.projection", "auto (the mesh's UVs, else box), mesh, planar, cylindrical, spherical or box.").geometry(),
      D("painterly:uv.axis", "The projection's axis in object space: x, y, z or [x, y, z].")
          .type("choice", "\"y\"")
          .choices({"x", "y", "z"})
          .geometry(),
      D("painterly:uv.center", "The projection's centre in object space; default the bounds' centre.")
          .type("vec3")
          .geometry(),
      D("painterly:uv.scale", "UV scale: a number or [s, t], not 0 (negative mirrors).")
          .type("number", "1")
          .slider(0.1, 16, 0.1)
          .geometry(),
      D("painterly:uv.rotate", "UV rotation in degrees, counter-clockwise about (0, 0).").slider(-180, 180, 1).geometry(),
      D("painterly:uv.offset", "UV offset [s, t].").geometry(),
      D("painterly:uv.wrap", "Which coordinates wrap, so tiles repeat seamlessly: none, s, t or st.").geometry(),
      D("painterly:underpainting", "The underpainting, which stops short of the silhouette."),
      D("painterly:underpainting.color", "The underpainting's colour; default 0.55 × base_color."),
      D("painterly:underpainting.opacity", "The underpainting's opacity; also scales every stroke.").slider(0, 1, 0.01),
      D("painterly:underpainting.threshold", "Painted where the angle between V and N is below this, in degrees.")
          .slider(0, 90, 0.5),
      D("painterly:underpainting.noise", "The threshold varies by ± this many degrees.").slider(0, 30, 0.5),
      D("painterly:underpainting.noise_scale", "Feature size of the threshold's noise, in object sizes.")
          .slider(0.01, 1, 0.01),
      D("painterly:underpainting.edge", "lines (default): bare beyond the angle only near the silhouette lines; normal: Pal's V·N model."),
      D("painterly:underpainting.edge_width", "edge lines: bare (beyond the angle) only within this many pixels of a silhouette line.")
          .slider(0, 40, 0.5),
      D("painterly:underpainting.edge_noise", "edge lines: that width varies by ± this many pixels.").slider(0, 20, 0.5),
      D("painterly:outline", "A broken outline: the silhouette lines as noisy strokes, or where V·N is below a threshold."),
      D("painterly:outline.color", "The outline's colour."),
      D("painterly:outline.opacity", "The outline's opacity; 0 turns it off.").slider(0, 1, 0.01),
      D("painterly:outline.threshold", "Drawn where V·N < threshold + noise: larger is thicker.").slider(0, 1, 0.01),
      D("painterly:outline.noise", "The threshold varies by ± this, so the line breaks.").slider(0, 1, 0.01),
      D("painterly:outline.noise_scale", "Feature size of the outline's noise, in object sizes.").slider(0.01, 1, 0.01),
      D("painterly:outline.above_strokes", "Paint the outline over the strokes instead of under them (blend only)."),
      D("painterly:outline.source", "lines (default): the silhouette lines drawn as noisy strokes; normal: Pal's V·N band."),
      D("painterly:outline.width", "source lines: the strokes' mean width in pixels.").slider(0, 20, 0.1),
      D("painterly:strokes", "The layers of tiled, jittered brush strokes."),
      D("painterly:strokes.layers", "Stroke layers N; layer k tiles texture space k×k times.").slider(0, 8, 1),
      D("painterly:strokes.brushes", "1 to 16 brushes (builtin:NAME or image paths); each tile picks one at random.")
          .type("json", R"(["builtin:round", "builtin:flat", "builtin:tapered"])"),
      D("painterly:strokes.opacity", "The strokes' opacity.").slider(0, 1, 0.01),
      D("painterly:strokes.size", "A stroke's brush-image width, in tiles.").slider(0.1, 4, 0.05),
      D("painterly:strokes.rotate", "The strokes' direction in UV space, degrees from +s towards +t.")
          .slider(-180, 180, 1),
      D("painterly:strokes.tones", "Light levels per stroke; 0 is continuous (1 is not allowed).").slider(0, 16, 1),
      D("painterly:strokes.noise", "How far noise moves the tile coordinates, in tiles.").slider(0, 1, 0.01),
      D("painterly:strokes.noise_scale", "Feature size of the tile noise, in object sizes.").slider(0.01, 2, 0.01),
      D("painterly:strokes.thickness", "km: the paint thickness of a fully opaque stroke.").slider(0.1, 4, 0.05),
      D("painterly:strokes.jitter", "Random variation of each stroke."),
      D("painterly:strokes.jitter.position", "Of a tile: 1 puts a stroke's centre anywhere in its tile.")
          .slider(0, 1, 0.01),
      D("painterly:strokes.jitter.scale", "A stroke's size varies by × (1 ± this).").slider(0, 0.95, 0.01),
      D("painterly:strokes.jitter.rotation", "A stroke's angle varies by ± this many degrees.").slider(0, 180, 1),
      D("painterly:strokes.jitter.color", "A stroke's colour varies by × (1 ± this), 70% value, 30% hue.")
          .slider(0, 1, 0.01),
      D("painterly:depth_cue", "Atmospheric perspective: colours shift toward the atmosphere with distance."),
      D("painterly:depth_cue.color", "The atmosphere's colour."),
      D("painterly:depth_cue.units", "relative: near and far are fractions of the scene's size; absolute: world units."),
      D("painterly:depth_cue.near", "Distance from the eye where the shift starts, in scene sizes (or units).")
          .slider(0, 10, 0.05),
      D("painterly:depth_cue.far", "Distance from the eye where the shift is full; greater than near.")
          .slider(0, 20, 0.05),
      D("painterly:depth_cue.amount", "The full shift.").slider(0, 1, 0.01),
      D("painterly:depth_cue.fewer_strokes", "Fade the finest stroke layers with distance."),
      D("painterly:depth_cue.far_layers", "Stroke layers left at far.").slider(0, 8, 1),
      D("painterly:bump", "A bump from the overpainting's paint."),
      D("painterly:bump.strength", "How far a unit change of paint per finest tile tilts the normal; 0 is off.")
          .slider(0, 0.2, 0.001),
  };
}

// docs/lines.md § Reference: the line layer any look can add, and the lines look.
std::vector<Row> line_rows() {
  std::vector<Row> rows = {
      D("lines:fill", "The colour the lines look paints its objects with, under the lines."),
      D("lines:fill_opacity", "The fill's opacity; 0 leaves the objects bare paper.").slider(0, 1, 0.01),
  };
  for (const std::string look : {"phong", "watercolor", "painterly", "lines"}) {
    const std::string p = look + ":lines";
    std::vector<Row> look_lines = {
        D(p, "Feature lines drawn over this style's objects: silhouettes, creases, borders, intersections, "
                 "suggestive contours, material boundaries (docs/lines.md)."),
        D(p + ".width", "Line width, in pixels or (width_unit object) as a fraction of the object's radius.")
            .slider(0, 10, 0.05),
        D(p + ".color", "The lines' colour."),
        D(p + ".opacity", "The lines' opacity; 0 hides them.").slider(0, 1, 0.01),
        D(p + ".width_unit", "pixels: widths in pixels; object: a fraction of the object's projected radius."),
        D(p + ".crease_angle", "An edge whose faces turn by more than this many degrees is a crease.").slider(0, 180, 1),
        D(p + ".color_from", "fixed: the colour given; surface: the colour of the painted surface, darkened; "
                             "material: the object's material's base colour, darkened."),
        D(p + ".darken", "color_from surface or material: that colour times this.").slider(0, 1, 0.01),
        D(p + ".taper", "Each stroke thins to nothing over this many pixels at its ends.").slider(0, 100, 0.5),
        D(p + ".depth", "Width × (object distance / point distance)^depth: nearer is thicker.").slider(0, 4, 0.05),
        D(p + ".shadow", "Width × (1 + shadow × (1 − the light reaching the line)): thicker in shadow.").slider(0, 4, 0.05),
        D(p + ".curvature", "Width × (line curvature × object radius)^curvature, within ¼–4: > 0 thicker where the "
                            "line bends, < 0 where it runs straight.")
            .slider(-2, 2, 0.05),
        D(p + ".hidden", "Lines behind surfaces (quantitative invisibility above 0)."),
        D(p + ".hidden.style", "none (not drawn), dashed or faint."),
        D(p + ".hidden.opacity", "Hidden lines' opacity, times the line's.").slider(0, 1, 0.01),
        D(p + ".hidden.width", "Hidden lines' width, times the line's.").slider(0, 4, 0.05),
        D(p + ".hidden.dash", "Dashed: dash length in pixels.").slider(0.5, 50, 0.5),
        D(p + ".hidden.gap", "Dashed: gap length in pixels.").slider(0.5, 50, 0.5),
        D(p + ".wobble", "Strokes move sideways by noise fixed to the surface, so it does not swim."),
        D(p + ".wobble.amplitude", "How far, in pixels.").slider(0, 10, 0.1),
        D(p + ".wobble.scale", "The noise's feature size in object units.").slider(0.01, 2, 0.01),
        D(p + ".overdraw", "Sketchy overdraw: extra passes of each stroke, each with its own wobble."),
        D(p + ".overdraw.passes", "Extra passes.").slider(0, 8, 1),
        D(p + ".overdraw.offset", "How far each pass strays, in pixels.").slider(0, 10, 0.1),
    };
    const std::pair<const char*, const char*> types[] = {
        {"silhouette", "contours where N·V = 0 and edges between front and back faces."},
        {"crease", "edges sharper than crease_angle, and hard edges (split normals)."},
        {"border", "open mesh boundaries."},
        {"intersection", "where this object's surface crosses another object's."},
        {"suggestive", "suggestive contours (DeCarlo et al. 2003): where the radial curvature is zero and grows "
                       "toward the eye; off by default."},
        {"material", "edges this object shares with an object of another material (glTF primitives, OBJ groups)."},
        {"ridge", "ridges (Ohtake et al. 2004): convex crests where the larger curvature is greatest across them; "
                  "off by default."},
        {"valley", "valleys: concave troughs where the smaller curvature is least across them; off by default."},
    };
    for (const auto& [type, what] : types) {
      const std::string t = p + "." + type;
      look_lines.push_back(D(t, std::string("This line type's own style: ") + what));
      look_lines.push_back(D(t + ".enabled", "Draw this line type."));
      look_lines.push_back(D(t + ".width", "This type's width (default: the lines' width).").slider(0, 10, 0.05));
      look_lines.push_back(D(t + ".color", "This type's colour (default: the lines' colour)."));
      look_lines.push_back(D(t + ".opacity", "This type's opacity (default: the lines' opacity).").slider(0, 1, 0.01));
    }
    look_lines.push_back(D(p + ".suggestive.threshold",
                           "Suggestive contours: the least derivative of the radial curvature drawn, times the "
                           "object's radius squared; higher keeps only the strongest.")
                             .slider(0, 20, 0.05));
    look_lines.push_back(D(p + ".ridge.threshold",
                           "Ridges: the least principal curvature drawn, times the object's radius; a sphere's is 1.")
                             .slider(0, 50, 0.1));
    look_lines.push_back(D(p + ".valley.threshold",
                           "Valleys: the least (concave) principal curvature drawn, times the object's radius.")
                             .slider(0, 50, 0.1));
    look_lines.push_back(D(p + ".paint", "Watercolor: the line's pigment, glazed by Kubelka–Munk over the finished painting.")
                             .type("paint", "\"burnt_umber\""));
    look_lines.push_back(
        D(p + ".thickness", "Watercolor: the glaze's paint thickness where a line covers a pixel.").slider(0, 4, 0.01));
    for (Row& row : look_lines) rows.push_back(std::move(row));
  }
  return rows;
}

const std::map<std::string, ParameterDescription, std::less<>>& table() {
  static const std::map<std::string, ParameterDescription, std::less<>> rows = [] {
    std::map<std::string, ParameterDescription, std::less<>> map;
    for (auto* make : {&look_rows, &scene_rows, &phong_rows, &watercolor_rows, &painterly_rows, &line_rows})
      for (Row& row : make()) map.emplace(std::move(row.pattern), std::move(row.value));
    return map;
  }();
  return rows;
}

}  // namespace

const ParameterDescription* find_parameter_description(std::string_view pattern) {
  const auto found = table().find(pattern);
  return found == table().end() ? nullptr : &found->second;
}

std::vector<std::string> parameter_description_patterns() {
  std::vector<std::string> patterns;
  for (const auto& [pattern, description] : table()) patterns.push_back(pattern);
  return patterns;
}

}  // namespace limner
