// Reading a style's `lines` object (docs/lines.md § Reference).
#include "lines/line_style.h"

#include "core/parameter_table.h"
#include "pigment/paint_library.h"

namespace limner {

namespace {

constexpr const char* kDefaultLinePaint = "burnt_umber";

// Suggestive contours, ridges and valleys cost a curvature estimate and are a
// matter of taste: off unless asked for. Every other type is on.
bool enabled_by_default(LineType type) {
  return type != LineType::Suggestive && type != LineType::Ridge && type != LineType::Valley;
}

using namespace parameter;

const ParameterDocs kReference{"docs/lines.md", "Reference: every key", ""};

const char* const kTypeWhat[kLineTypeCount] = {
    "contours where N·V = 0 and edges between front and back faces.",
    "edges sharper than crease_angle, and hard edges (split normals).",
    "open mesh boundaries.",
    "where this object's surface crosses another object's.",
    "suggestive contours (DeCarlo et al. 2003): where the radial curvature is zero and grows toward the eye; off by default.",
    "edges this object shares with an object of another material (glTF primitives, OBJ groups).",
    "ridges (Ohtake et al. 2004): convex crests where the larger curvature is greatest across them; off by default.",
    "valleys: concave troughs where the smaller curvature is least across them; off by default.",
};

const ParameterTable& line_table() {
  static const LineStyle style;
  static const LineTypeStyle shared;
  static const ParameterTable table = [] {
    std::vector<ParameterSpec> keys = {
        real("width", shared.width).range(0, 1000).slider(0, 10, 0.05).in("pixels")
            .describe("Line width, in pixels or (width_unit object) as a fraction of the object's radius."),
        color("color", shared.color).describe("The lines' colour."),
        real("opacity", shared.opacity).range(0, 1).slider(0, 1, 0.01).describe("The lines' opacity; 0 hides them."),
        choice("width_unit", "pixels", {"pixels", "object"})
            .describe("pixels: widths in pixels; object: a fraction of the object's projected radius."),
        real("crease_angle", style.crease_angle_degrees).range(0, 180).slider(0, 180, 1).in("degrees")
            .describe("An edge whose faces turn by more than this many degrees is a crease."),
        choice("color_from", "fixed", {"fixed", "surface", "material"})
            .describe("fixed: the colour given; surface: the colour of the painted surface, darkened; material: the object's material's base colour, darkened."),
        real("darken", style.darken).range(0, 1).slider(0, 1, 0.01).describe("color_from surface or material: that colour times this."),
        real("taper", style.taper).range(0, 10000).slider(0, 100, 0.5).in("pixels")
            .describe("Each stroke thins to nothing over this many pixels at its ends."),
        real("depth", style.depth).range(0, 4).slider(0, 4, 0.05)
            .describe("Width × (object distance / point distance)^depth: nearer is thicker."),
        real("shadow", style.shadow).range(0, 100).slider(0, 4, 0.05)
            .describe("Width × (1 + shadow × (1 − the light reaching the line)): thicker in shadow."),
        real("curvature", style.curvature).range(-4, 4).slider(-2, 2, 0.05)
            .describe("Width × (line curvature × object radius)^curvature, within ¼–4: > 0 thicker where the line bends, < 0 where it runs straight."),
    };
    for (int t = 0; t < kLineTypeCount; ++t)
      keys.push_back(object(kLineTypeNames[t]).describe(std::string("This line type's own style: ") + kTypeWhat[t]));
    keys.push_back(object("hidden").describe("Lines behind surfaces (quantitative invisibility above 0)."));
    keys.push_back(object("wobble").describe("Strokes move sideways by noise fixed to the surface, so it does not swim."));
    keys.push_back(object("overdraw").describe("Sketchy overdraw: extra passes of each stroke, each with its own wobble."));
    keys.push_back(paint("paint", kDefaultLinePaint)
                       .describe("Watercolor: the line's pigment, glazed by Kubelka–Munk over the finished painting."));
    keys.push_back(real("thickness", style.thickness).range(0, 100).slider(0, 4, 0.01)
                       .describe("Watercolor: the glaze's paint thickness where a line covers a pixel."));
    return ParameterTable("lines", kReference, std::move(keys));
  }();
  return table;
}

// A line type's own object: its width, colour and opacity default to the lines' own.
ParameterTable type_table(int t) {
  static const LineStyle style;
  const LineType type = LineType(t + 1);
  std::vector<ParameterSpec> keys = {
      boolean("enabled", enabled_by_default(type)).describe("Draw this line type."),
      derived(real("width", 0.0f)).range(0, 1000).slider(0, 10, 0.05).in("pixels")
          .describe("This type's width (default: the lines' width)."),
      derived(color("color", Rgb::Zero())).describe("This type's colour (default: the lines' colour)."),
      derived(real("opacity", 1.0f)).range(0, 1).slider(0, 1, 0.01).describe("This type's opacity (default: the lines' opacity)."),
  };
  if (type == LineType::Suggestive)
    keys.push_back(real("threshold", style.suggestive_threshold).range(0, 1e6).slider(0, 20, 0.05)
                       .describe("Suggestive contours: the least derivative of the radial curvature drawn, times the object's radius squared; higher keeps only the strongest."));
  if (type == LineType::Ridge)
    keys.push_back(real("threshold", style.ridge_threshold).range(0, 1e6).slider(0, 50, 0.1)
                       .describe("Ridges: the least principal curvature drawn, times the object's radius; a sphere's is 1."));
  if (type == LineType::Valley)
    keys.push_back(real("threshold", style.valley_threshold).range(0, 1e6).slider(0, 50, 0.1)
                       .describe("Valleys: the least (concave) principal curvature drawn, times the object's radius."));
  // One row in docs/lines.md for every type's object; its thresholds have rows of their own.
  return ParameterTable(std::string("lines.") + kLineTypeNames[t], {}, std::move(keys));
}

const ParameterTable& hidden_table() {
  static const LineStyle style;
  static const ParameterTable table(
      "lines.hidden", {"docs/lines.md", "Reference: every key", "hidden."},
      {
          choice("style", "none", {"none", "dashed", "faint"}).describe("none (not drawn), dashed or faint."),
          real("opacity", style.hidden_opacity).range(0, 1).slider(0, 1, 0.01).describe("Hidden lines' opacity, times the line's."),
          real("width", style.hidden_width).range(0, 10).slider(0, 4, 0.05).describe("Hidden lines' width, times the line's."),
          real("dash", style.dash).range(0.5, 1000).slider(0.5, 50, 0.5).in("pixels").describe("Dashed: dash length in pixels."),
          real("gap", style.gap).range(0.5, 1000).slider(0.5, 50, 0.5).in("pixels").describe("Dashed: gap length in pixels."),
      });
  return table;
}

const ParameterTable& wobble_table() {
  static const LineStyle style;
  static const ParameterTable table(
      "lines.wobble", {"docs/lines.md", "Reference: every key", "wobble."},
      {
          real("amplitude", style.wobble).range(0, 100).slider(0, 10, 0.1).in("pixels").describe("How far, in pixels."),
          real("scale", style.wobble_scale).range(1e-4, 1e4).slider(0.01, 2, 0.01).in("object units")
              .describe("The noise's feature size in object units."),
      });
  return table;
}

const ParameterTable& overdraw_table() {
  static const LineStyle style;
  static const ParameterTable table(
      "lines.overdraw", {"docs/lines.md", "Reference: every key", "overdraw."},
      {
          integer("passes", style.overdraw).range(0, 8).slider(0, 8, 1).describe("Extra passes."),
          real("offset", style.overdraw_offset).range(0, 100).slider(0, 10, 0.1).in("pixels")
              .describe("How far each pass strays, in pixels."),
      });
  return table;
}


// A line type's own object: its keys default to the shared ones.
LineTypeStyle read_type_style(const Parameters& params, const LineTypeStyle& shared, LineType type, LineStyle& style) {
  const ParameterTable keys = type_table(int(type) - 1);
  LineTypeStyle result = shared;
  result.enabled = read_bool(params, keys["enabled"]);
  result.width = read_float(params, keys["width"], shared.width);
  result.color = read_color(params, keys["color"], shared.color);
  result.opacity = read_float(params, keys["opacity"], shared.opacity);
  if (type == LineType::Suggestive) style.suggestive_threshold = read_float(params, keys["threshold"]);
  if (type == LineType::Ridge) style.ridge_threshold = read_float(params, keys["threshold"]);
  if (type == LineType::Valley) style.valley_threshold = read_float(params, keys["threshold"]);
  params.finish();
  return result;
}

void read_hidden(const Parameters& params, LineStyle& style) {
  const ParameterTable& keys = hidden_table();
  const std::string mode = read_choice(params, keys["style"]);
  style.hidden = mode == "dashed" ? HiddenLines::Dashed : mode == "faint" ? HiddenLines::Faint : HiddenLines::None;
  style.hidden_opacity = read_float(params, keys["opacity"]);
  style.hidden_width = read_float(params, keys["width"]);
  style.dash = read_float(params, keys["dash"]);
  style.gap = read_float(params, keys["gap"]);
  params.finish();
}

}  // namespace

LineStyle read_line_style(const Parameters& params, LineCompositing compositing, const PaintLibrary* paints) {
  LineStyle style;
  style.compositing = compositing;
  const ParameterTable& keys = line_table();
  LineTypeStyle shared;
  shared.width = read_float(params, keys["width"]);
  shared.color = read_color(params, keys["color"]);
  shared.opacity = read_float(params, keys["opacity"]);
  style.width_unit = read_choice(params, keys["width_unit"]) == "object" ? WidthUnit::Object : WidthUnit::Pixels;
  style.crease_angle_degrees = read_float(params, keys["crease_angle"]);
  const std::string color_from = read_choice(params, keys["color_from"]);
  style.color_source = color_from == "surface"    ? LineColorSource::Surface
                       : color_from == "material" ? LineColorSource::Material
                                                  : LineColorSource::Fixed;
  style.darken = read_float(params, keys["darken"]);
  style.taper = read_float(params, keys["taper"]);
  style.depth = read_float(params, keys["depth"]);
  style.shadow = read_float(params, keys["shadow"]);
  style.curvature = read_float(params, keys["curvature"]);
  for (int t = 0; t < kLineTypeCount; ++t) {
    const char* name = kLineTypeNames[t];
    const LineType type = LineType(t + 1);
    if (auto child = params.optional_child(name)) style.types[t] = read_type_style(*child, shared, type, style);
    else style.types[t] = shared, style.types[t].enabled = enabled_by_default(type);
  }
  if (auto hidden = params.optional_child("hidden")) read_hidden(*hidden, style);
  if (auto wobble = params.optional_child("wobble")) {
    style.wobble = read_float(*wobble, wobble_table()["amplitude"]);
    style.wobble_scale = read_float(*wobble, wobble_table()["scale"]);
    wobble->finish();
  }
  if (auto overdraw = params.optional_child("overdraw")) {
    style.overdraw = read_int(*overdraw, overdraw_table()["passes"]);
    style.overdraw_offset = read_float(*overdraw, overdraw_table()["offset"]);
    overdraw->finish();
  }
  // Read for every look (a style switched between looks keeps its lines), used over watercolor.
  if (paints) {
    params.accept("paint");  // read by hand, with its declared default
    style.paint = params.has("paint") ? paints->resolve(params, "paint")
                                      : paints->resolve(Json(kDefaultLinePaint), params.location(), kDefaultLinePaint);
    style.thickness = read_float(params, keys["thickness"]);
  }
  params.finish();
  return style;
}

}  // namespace limner

namespace limner {

std::vector<ParameterTable> line_parameter_tables(const std::string& scope) {
  std::vector<ParameterTable> tables = {line_table().at(scope)};
  for (int t = 0; t < kLineTypeCount; ++t) tables.push_back(type_table(t).at(parameter_pattern(scope, kLineTypeNames[t])));
  tables.push_back(hidden_table().at(parameter_pattern(scope, "hidden")));
  tables.push_back(wobble_table().at(parameter_pattern(scope, "wobble")));
  tables.push_back(overdraw_table().at(parameter_pattern(scope, "overdraw")));
  return tables;
}

}  // namespace limner
