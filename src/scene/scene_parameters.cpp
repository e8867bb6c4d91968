#include "scene/scene_parameters.h"

#include "scene/scene_desc.h"

namespace limner {

using namespace parameter;

namespace {

const char* const kSceneFormat = "docs/scene-format.md";

}  // namespace

const ParameterTable& render_parameter_table() {
  static const RenderSettings defaults;
  static const ParameterTable table(
      "render", {kSceneFormat, "`render`", ""},
      {
          integer("width", defaults.width).range(1, 16384).slider(16, 2048, 1).in("pixels").describe("Image width in pixels."),
          integer("height", defaults.height).range(1, 16384).slider(16, 2048, 1).in("pixels").describe("Image height in pixels."),
          integer("spp", defaults.spp).range(1, 65536).slider(1, 256, 1)
              .describe("Samples per pixel: stratified, jittered, seeded by seed, pixel, sample and frame."),
          integer("seed", int(defaults.seed)).at_least(0).slider(0, 100, 1)
              .describe("Changes every sample position; the same seed gives the same bytes."),
          color("paper", defaults.paper).as("color")
              .describe("The canvas every look paints on: a colour, or {color, grain, relief} (docs/watercolor.md § Paper)."),
          derived(color("background", defaults.paper))
              .describe("The colour behind every object (the paper by default), opaque or as the PNG/TIFF colour where A = 0."),
          derived(real("background_alpha", 1.0f)).range(0, 1).slider(0, 1, 0.01)
              .describe("1 puts the background (the paper) behind everything, 0 leaves it transparent; default 1 for painted looks."),
          boolean("effects", defaults.effects)
              .describe("The watercolor's media effects, paper grain and relief; off gives Lum & Ma's look exactly."),
          choice("filter", "tent", {"tent", "box"})
              .describe("Pixel filter, tent or box, sampled by importance so every sample has weight 1."),
          real("filter_radius", 1.0f).default_when("filter", {"box"}, json_number(0.5f)).range(0.05, 4)
              .slider(0.05, 4, 0.05).in("pixels").describe("The pixel filter's half-width in pixels."),
          boolean("adaptive", defaults.adaptive)
              .describe("Adaptive antialiasing: spp/16 samples everywhere first, all spp only where the image needs them (edges, creases, contrast)."),
          real("adaptive_threshold", defaults.adaptive_threshold).range(0, 1).slider(0, 0.2, 0.005)
              .describe("Adaptive antialiasing: the linear colour or alpha difference between neighbouring pixels above which a pixel gets every sample; 0 refines every pixel that differs at all."),
          real("dicing_rate", defaults.dicing_rate).range(0, 1024).slider(0, 8, 0.25).in("pixels").prepared()
              .describe("Subdivision by screen size: an object is subdivided no further than where its triangle edges come to about this many pixels (up to its own subdivision level); 0 takes every level as asked."),
      });
  return table;
}

const ParameterTable& paper_parameter_table() {
  static const RenderSettings defaults;
  static const ParameterTable table(
      "render.paper", {"docs/watercolor.md", "Paper (`render.paper`", ""},
      {
          color("color", defaults.paper).describe("The paper's colour: the watercolor's paper, the painter's ground."),
          object("grain").describe("The paper's grain, a height field fixed to the image (it does not move with the camera)."),
          object("relief").describe("The paper's own shading: its grain lit by a light of its own."),
      });
  return table;
}

const ParameterTable& paper_grain_parameter_table() {
  static const PaperDesc defaults;
  static const ParameterTable table(
      "render.paper.grain", {"docs/watercolor.md", "Paper (`render.paper`", "grain."},
      {
          real("size", defaults.grain_size).range(0.25, 4096).slider(0.5, 32, 0.25).in("pixels")
              .describe("Procedural grain: feature size in pixels of the scene's image size."),
          real("size_mm", 0.25f).range(0.001, 1000).in("millimetres")
              .describe("Procedural grain: feature size in millimetres on the printed sheet (with dpi)."),
          real("dpi", 300.0f).range(1, 10000).in("dots per inch")
              .describe("The print resolution size_mm is measured at, in dots per inch."),
          number("seed", defaults.grain_seed).range(0, 4294967295.0).slider(0, 31, 1).describe("Another sheet of the same grain."),
          integer("octaves", defaults.grain_octaves).range(1, 8).slider(1, 8, 1)
              .describe("Noise octaves of the grain, each half the size of the previous."),
          derived(text("image", ""))
              .describe("A grey image tiled over the pixels as the grain's height, instead of noise."),
      });
  return table;
}

const ParameterTable& paper_relief_parameter_table() {
  static const PaperDesc defaults;
  static const ParameterTable table(
      "render.paper.relief", {"docs/watercolor.md", "Paper (`render.paper`", "relief."},
      {
          real("strength", defaults.relief).range(0, 4).slider(0, 1, 0.01)
              .describe("How strongly the grain's relief shades the paper; 0 is flat."),
          real("azimuth", defaults.light_azimuth_degrees).range(-360, 360).slider(-180, 180, 1).in("degrees")
              .describe("The relief light's direction in the image, degrees from +x toward up."),
          real("elevation", defaults.light_elevation_degrees).range(1, 90).slider(1, 90, 1).in("degrees")
              .describe("The relief light's height above the sheet, in degrees."),
      });
  return table;
}

const ParameterTable& camera_parameter_table() {
  static const CameraDesc defaults;
  static const ParameterTable table(
      "camera", {kSceneFormat, "`camera`", ""},
      {
          choice("type", "perspective", {"perspective", "orthographic"}).describe("Perspective or orthographic projection."),
          real("fov", defaults.fov_degrees).range(0.01, 179).slider(5, 120, 0.5).in("degrees")
              .describe("Perspective: the vertical field of view in degrees."),
          real("height", defaults.ortho_height).at_least(1e-6).slider(0.1, 20, 0.1).in("world units")
              .describe("Orthographic: the visible world height; the width follows the image's aspect."),
          vec3("position", defaults.position).in("world units").describe("The eye, in world space."),
          vec3("look_at", defaults.look_at).in("world units").describe("The point the camera looks at."),
          vec3("up", defaults.up).describe("The image's up direction; must not be parallel to the view."),
          text("name", "").describe("A name for the camera, shown by limner info."),
      });
  return table;
}

const ParameterTable& light_parameter_table() {
  static const LightDesc defaults;
  static const ParameterTable table(
      "lights[]", {kSceneFormat, "`lights`", ""},
      {
          choice("type", "directional", {"directional", "point", "spot", "ambient"})
              .describe("Directional, point, spot or ambient."),
          text("name", "").describe("A name for the light, shown by limner info."),
          color("color", defaults.color).describe("The light's colour."),
          real("intensity", defaults.intensity).at_least(0).slider(0, 4, 0.01)
              .describe("A scale factor; point and spot lights fall off as 1/d²."),
          boolean("shadows", defaults.cast_shadows).describe("Trace shadow rays for this light."),
          vec3("direction", defaults.direction).when("type", {"directional", "spot"})
              .describe("Directional and spot: the way the light travels."),
          vec3("position", defaults.position).when("type", {"point", "spot"}).in("world units")
              .describe("Point and spot: where the light is, in world space."),
          real("outer_cone", defaults.outer_cone_degrees).when("type", {"spot"}).range(0, 90).slider(0, 90, 0.5)
              .in("degrees").describe("Spot: the half-angle in degrees beyond which there is no light."),
          real("inner_cone", defaults.inner_cone_degrees).when("type", {"spot"}).range(0, 90).slider(0, 90, 0.5)
              .in("degrees")
              .describe("Spot: the half-angle in degrees of full intensity, falling off smoothly to outer_cone (at most outer_cone)."),
      });
  return table;
}

const ParameterTable& object_parameter_table() {
  static const ParameterTable table(
      "objects[]", {kSceneFormat, "`objects`", ""},
      {
          derived(text("mesh", "")).prepared()
              .describe("builtin:NAME (teapot, sphere, torus, cylinder, plane, cube, cup) or a mesh file path."),
          text("name", "").describe("A name for the object; the mesh's by default."),
          object("transform").describe("Scale, then rotate (X, Y, Z, degrees), then translate; or a 4×4 matrix of four rows."),
          text("style", "").as("choice").describe("The key of styles that paints this object; empty: the default look."),
          integer("subdivision", 0).range(0, 6).slider(0, 4, 1).prepared()
              .describe("Loop subdivision level, vertices on the limit surface."),
      });
  return table;
}

const ParameterTable& transform_parameter_table() {
  static const ParameterTable table(
      "objects[].transform", {},  // one row of each object in docs/scene-format.md
      {
          vec3("translate", Vec3f::Zero()).in("world units").describe("Translation in world units."),
          vec3("rotate", Vec3f::Zero()).in("degrees")
              .describe("Rotation in degrees about X, then Y, then Z (Blender's XYZ Euler)."),
          real("scale", 1.0f).slider(0.1, 4, 0.01).describe("Scale: one number for all axes or [x, y, z]; not zero."),
      });
  return table;
}

const ParameterTable& import_parameter_table() {
  static const ParameterTable table(
      "import[]", {kSceneFormat, "`import`", ""},
      {
          derived(text("file", "")).prepared().describe("The glTF or mesh file of this import entry."),
          text("style", "").describe("The style of every object of the file (an assign entry or its own may replace it)."),
          integer("subdivision", 0).range(0, 6).slider(0, 4, 1).prepared()
              .describe("Loop subdivision level of every object of the file."),
          object("transform").describe("Applied to every object of the file after its own node transforms."),
      });
  return table;
}

const ParameterTable& assign_parameter_table() {
  static const ParameterTable table(
      "assign[]", {"docs/scene-format.md", "An `assign` entry", ""},
      {
          raw("objects", nullptr).describe("Object names or globs (Helmet*) this entry is for."),
          raw("material", nullptr).describe("Material names or globs this entry is for."),
          text("style", "").describe("The style the chosen objects get."),
          integer("subdivision", 0).range(0, 6).slider(0, 4, 1).prepared()
              .describe("The chosen objects' Loop subdivision level."),
          object("transform").describe("Applied after the chosen objects' own transforms."),
      });
  return table;
}

const ParameterTable& animation_parameter_table() {
  static const ParameterTable table(
      "animation", {"docs/animation.md", "Keyframes", ""},
      {
          raw("frames", Json::array({1, 1}))
              .describe("The shot's first and last frame, [first, last]; the first is what a still shows."),
          number("fps", 24.0).range(0.001, 10000).slider(1, 60, 1).in("frames per second")
              .describe("Frames per second: the video's rate and the rate glTF animations are sampled at."),
          choice("sample_pattern", "fixed", {"fixed", "per_frame"})
              .describe("fixed: the same sample positions every frame; per_frame: the frame seeds them too."),
          raw("clip", nullptr)
              .describe("Which animation of an imported glTF plays: its name, its index, or \"all\"; by default all of them if they move different nodes, else the first."),
          array("tracks").describe("Keyframe tracks, each on one --set path."),
      });
  return table;
}

const ParameterTable& animation_track_parameter_table() {
  static const ParameterTable table(
      "animation.tracks[]", {"docs/animation.md", "A track", ""},
      {
          derived(text("path", "")).describe("The --set path the track animates, e.g. objects.0.transform.rotate."),
          choice("interpolation", "linear", {"linear", "step", "smooth"}).describe("Between keys: linear, step or smooth."),
          raw("keys", nullptr).describe("[[frame, value], …] with frames increasing."),
      });
  return table;
}

std::vector<ParameterTable> scene_parameter_tables() {
  const ParameterTable top(
      "", {},  // docs/scene-format.md: a section per key
      {
          section("render").describe("Image size, sampling, paper and pixel filter."),
          object("camera").as("object")
              .describe("The camera: an object, or an imported file's camera by name or index, or \"auto\"; without it the first file camera, else the automatic framing."),
          array("lights").describe("The lights; without them a key, a fill and an ambient light."),
          array("objects").describe("The objects: a mesh each, with a transform, a style and a subdivision level."),
          ParameterSpec{"styles", "styles"}.describe("Named styles: a look and its parameters; objects refer to them by name."),
          ParameterSpec{"paints", "paints"}.describe("Named paints for Kubelka–Munk layers, read in file order; layers refer to them by name."),
          raw("import", nullptr).prepared()
              .describe("A glTF or mesh file, or an array of them, whose meshes, cameras and lights join the scene."),
          array("assign").describe("Styles, subdivision and transforms for objects chosen by name or material, in order."),
          section("animation").describe("The shot's frames, rate and keyframe tracks (docs/animation.md)."),
      });
  const ParameterTable paints("paints", {},  // docs/scene-format.md § `paints`, in prose
                              {paint("*", nullptr).describe("A scene paint: a built-in name, {K, S} or {over_white, over_black}.")});
  return {top,
          render_parameter_table(),
          paper_parameter_table(),
          paper_grain_parameter_table(),
          paper_relief_parameter_table(),
          camera_parameter_table(),
          light_parameter_table(),
          object_parameter_table(),
          transform_parameter_table(),
          import_parameter_table(),
          transform_parameter_table().at("import[].transform"),
          assign_parameter_table(),
          transform_parameter_table().at("assign[].transform"),
          animation_parameter_table(),
          animation_track_parameter_table(),
          paints};
}

}  // namespace limner
