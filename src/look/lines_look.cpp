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

std::unique_ptr<Look> create_lines_look(const Parameters& params) {
  LinesLookParameters parameters;
  parameters.fill = params.get_color("fill", parameters.fill);
  parameters.fill_opacity = params.get_float("fill_opacity", parameters.fill_opacity, 0.0f, 1.0f);
  return std::make_unique<LinesLook>(parameters);
}

}  // namespace limner
