#include "look/lines_look.h"

namespace limner {

void LinesLook::shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const {
  (void)point;
  (void)lights;
  result.stack.clear();
  result.stack.compositing = Compositing::Blend;
  if (parameters_.fill_opacity > 0.0f) {
    PaintLayer layer;
    layer.color = parameters_.fill;
    layer.opacity = parameters_.fill_opacity;
    result.stack.layers.push_back(layer);
  }
}

const ParameterTable& lines_look_parameter_table() {
  using namespace parameter;
  static const LinesLookParameters d;
  static const ParameterTable table(
      "lines:", {"docs/lines.md", "The `lines` look's own keys", ""},
      {
          color("fill", d.fill).describe("The colour the lines look paints its objects with, under the lines."),
          real("fill_opacity", d.fill_opacity).range(0, 1).slider(0, 1, 0.01)
              .describe("The fill's opacity; 0 leaves the objects bare paper."),
      });
  return table;
}

std::unique_ptr<Look> create_lines_look(const Parameters& params) {
  const ParameterTable& keys = lines_look_parameter_table();
  LinesLookParameters parameters;
  parameters.fill = read_color(params, keys["fill"]);
  parameters.fill_opacity = read_float(params, keys["fill_opacity"]);
  return std::make_unique<LinesLook>(parameters);
}

}  // namespace limner
