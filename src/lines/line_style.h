// How a look draws its feature lines: one style per line type (on or off,
// width, colour, opacity), what to do with hidden lines, and the stroke
// effects (taper, depth, wobble anchored to the surface, sketchy overdraw).
// Read from a style's `lines` object (docs/lines.md) by read_line_style.
#pragma once

#include "core/color.h"
#include "core/parameter_table.h"
#include "core/parameters.h"
#include "lines/line_type.h"
#include "pigment/paint.h"

#include <array>
#include <string>
#include <vector>

namespace limner {

class PaintLibrary;

enum class WidthUnit { Pixels, Object };       // pixels, or a fraction of the object's projected radius
// The given colour, the painted surface beneath made darker, or the object's material's base colour made darker.
enum class LineColorSource { Fixed, Surface, Material };
enum class HiddenLines { None, Dashed, Faint };
// Over watercolor the line is a Kubelka–Munk glaze on the finished pixel; over
// the other looks an alpha blend (docs/lines.md § Compositing).
enum class LineCompositing { Blend, KubelkaMunk };

struct LineTypeStyle {
  bool enabled = true;
  float width = 1.5f;  // in `width_unit`s
  Rgb color = Rgb(0.02f, 0.02f, 0.025f);
  float opacity = 1.0f;
};

struct LineStyle {
  std::array<LineTypeStyle, kLineTypeCount> types;
  float crease_angle_degrees = 40.0f;  // dihedral angle above which an edge is a crease
  // Suggestive contours: the least D_ŵ κ_r drawn, × the object's bounding radius² (dimensionless).
  float suggestive_threshold = 0.5f;
  WidthUnit width_unit = WidthUnit::Pixels;
  LineColorSource color_source = LineColorSource::Fixed;
  float darken = 0.35f;                // Surface and Material colours: that colour × this
  // Thickness along the stroke.
  float taper = 0.0f;                  // pixels over which each end thins to nothing
  float depth = 0.0f;                  // width × (object distance / point distance)^depth
  float shadow = 0.0f;                 // width × (1 + shadow × (1 − the light reaching the point, 0…1)): thicker in shadow
  // Width by curvature: width × clamp((κ·R)^curvature, ¼, 4), κ the
  // curvature of the line on the film, R the object's radius on the film:
  // > 0 thicker where the line bends, < 0 where it runs straight.
  float curvature = 0.0f;
  // Hidden lines (quantitative invisibility > 0).
  HiddenLines hidden = HiddenLines::None;
  float hidden_opacity = 0.35f;        // dashed and faint: opacity × this
  float hidden_width = 0.75f;          // width × this
  float dash = 6.0f, gap = 4.0f;       // dashed: dash and gap lengths in pixels
  // Wobble: the stroke moves sideways by amplitude × noise(object-space point / scale).
  float wobble = 0.0f;                 // pixels
  float wobble_scale = 0.2f;           // object units
  // Pal's noisy outline (painterly `outline.source: "lines"`, not a `lines`
  // key): width × (1 + width_noise × noise(object point / (scale × object
  // size))), noise in about [−1, 1], so the line thins and breaks as Pal's
  // outline threshold ± noise does.
  float width_noise = 0.0f;
  float width_noise_scale = 0.08f;     // in object sizes (half the object's bounding box diagonal)
  // Sketchy overdraw: extra passes, each wobbled by its own noise.
  int overdraw = 0;
  float overdraw_offset = 1.0f;        // pixels
  LineCompositing compositing = LineCompositing::Blend;
  Paint paint;                         // Kubelka–Munk: the line's pigment
  float thickness = 1.0f;              // Kubelka–Munk: the paint thickness of a fully covered pixel

  // Ridges and valleys: the least |principal curvature| drawn, × the object's bounding radius (dimensionless).
  float ridge_threshold = 4.0f;
  float valley_threshold = 4.0f;

  LineStyle() {  // off unless asked for (line_parameters.cpp)
    for (const LineType type : {LineType::Suggestive, LineType::Ridge, LineType::Valley}) types[int(type) - 1].enabled = false;
  }

  const LineTypeStyle& of(LineType type) const { return types[int(type) - 1]; }
  bool any_enabled() const {
    for (const LineTypeStyle& style : types)
      if (style.enabled && style.opacity > 0.0f && style.width > 0.0f) return true;
    return false;
  }
};

// Reads a `lines` object (every key optional). `paints` resolves `paint`,
// which only Kubelka–Munk compositing uses; without it `paint` is not a key.
LineStyle read_line_style(const Parameters& params, LineCompositing compositing, const PaintLibrary* paints);

// A style's `lines` keys at `scope` ("watercolor:lines"), declared once
// (core/parameter_table.h); docs/lines.md § Reference lists them.
std::vector<ParameterTable> line_parameter_tables(const std::string& scope);

}  // namespace limner
