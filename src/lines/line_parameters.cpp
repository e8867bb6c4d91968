// Reading a style's `lines` object (docs/lines.md § Reference).
#include "lines/line_style.h"

#include "core/parameter_recorder.h"
#include "pigment/paint_library.h"

namespace limner {

namespace {

constexpr const char* kDefaultLinePaint = "burnt_umber";

// Suggestive contours, ridges and valleys cost a curvature estimate and are a
// matter of taste: off unless asked for. Every other type is on.
bool enabled_by_default(LineType type) {
  return type != LineType::Suggestive && type != LineType::Ridge && type != LineType::Valley;
}

// A line type's own object: its keys default to the shared ones.
LineTypeStyle read_type_style(const Parameters& params, const LineTypeStyle& shared, LineType type, LineStyle& style) {
  LineTypeStyle result = shared;
  result.enabled = params.get_bool("enabled", enabled_by_default(type));
  result.width = params.get_float("width", shared.width, 0.0f, 1000.0f);
  result.color = params.get_color("color", shared.color);
  result.opacity = params.get_float("opacity", shared.opacity, 0.0f, 1.0f);
  if (type == LineType::Suggestive)
    style.suggestive_threshold = params.get_float("threshold", style.suggestive_threshold, 0.0f, 1e6f);
  if (type == LineType::Ridge) style.ridge_threshold = params.get_float("threshold", style.ridge_threshold, 0.0f, 1e6f);
  if (type == LineType::Valley)
    style.valley_threshold = params.get_float("threshold", style.valley_threshold, 0.0f, 1e6f);
  params.finish();
  return result;
}

void read_hidden(const Parameters& params, LineStyle& style) {
  const std::string mode = params.get_choice("style", "none", {"none", "dashed", "faint"});
  style.hidden = mode == "dashed" ? HiddenLines::Dashed : mode == "faint" ? HiddenLines::Faint : HiddenLines::None;
  style.hidden_opacity = params.get_float("opacity", style.hidden_opacity, 0.0f, 1.0f);
  style.hidden_width = params.get_float("width", style.hidden_width, 0.0f, 10.0f);
  style.dash = params.get_float("dash", style.dash, 0.5f, 1000.0f);
  style.gap = params.get_float("gap", style.gap, 0.5f, 1000.0f);
  params.finish();
}

}  // namespace

LineStyle read_line_style(const Parameters& params, LineCompositing compositing, const PaintLibrary* paints) {
  LineStyle style;
  style.compositing = compositing;
  LineTypeStyle shared;
  shared.width = params.get_float("width", shared.width, 0.0f, 1000.0f);
  shared.color = params.get_color("color", shared.color);
  shared.opacity = params.get_float("opacity", shared.opacity, 0.0f, 1.0f);
  style.width_unit = params.get_choice("width_unit", "pixels", {"pixels", "object"}) == "object" ? WidthUnit::Object
                                                                                                   : WidthUnit::Pixels;
  style.crease_angle_degrees = params.get_float("crease_angle", style.crease_angle_degrees, 0.0f, 180.0f);
  const std::string color_from = params.get_choice("color_from", "fixed", {"fixed", "surface", "material"});
  style.color_source = color_from == "surface"    ? LineColorSource::Surface
                       : color_from == "material" ? LineColorSource::Material
                                                  : LineColorSource::Fixed;
  style.darken = params.get_float("darken", style.darken, 0.0f, 1.0f);
  style.taper = params.get_float("taper", style.taper, 0.0f, 10000.0f);
  style.depth = params.get_float("depth", style.depth, 0.0f, 4.0f);
  style.shadow = params.get_float("shadow", style.shadow, 0.0f, 100.0f);
  style.curvature = params.get_float("curvature", style.curvature, -4.0f, 4.0f);
  for (int t = 0; t < kLineTypeCount; ++t) {
    const char* name = kLineTypeNames[t];
    const LineType type = LineType(t + 1);
    if (auto child = params.optional_child(name)) style.types[t] = read_type_style(*child, shared, type, style);
    else style.types[t] = shared, style.types[t].enabled = enabled_by_default(type);
  }
  if (auto hidden = params.optional_child("hidden")) read_hidden(*hidden, style);
  if (auto wobble = params.optional_child("wobble")) {
    style.wobble = wobble->get_float("amplitude", style.wobble, 0.0f, 100.0f);
    style.wobble_scale = wobble->get_float("scale", style.wobble_scale, 1e-4f, 1e4f);
    wobble->finish();
  }
  if (auto overdraw = params.optional_child("overdraw")) {
    style.overdraw = overdraw->get_int("passes", style.overdraw, 0, 8);
    style.overdraw_offset = overdraw->get_float("offset", style.overdraw_offset, 0.0f, 100.0f);
    overdraw->finish();
  }
  // Read for every look (a style switched between looks keeps its lines), used over watercolor.
  if (paints) {
    record_parameter(params, "paint", "paint", kDefaultLinePaint);  // read by hand: the getters never see the default
    style.paint = params.has("paint") ? paints->resolve(params, "paint")
                                      : paints->resolve(Json(kDefaultLinePaint), params.location(), kDefaultLinePaint);
    style.thickness = params.get_float("thickness", style.thickness, 0.0f, 100.0f);
  }
  params.finish();
  return style;
}

}  // namespace limner
