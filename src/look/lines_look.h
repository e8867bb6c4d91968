// The `lines` look: lines on paper. The object itself is bare paper (or a
// flat fill), and its feature lines (the style's `lines` object, drawn with
// defaults when absent) are everything that shows (docs/lines.md).
#pragma once

#include "core/parameter_table.h"
#include "look/look.h"

namespace limner {

struct LinesLookParameters {
  Rgb fill = Rgb::Ones();
  float fill_opacity = 0.0f;  // 0: the paper shows through the object
};

class LinesLook final : public Look {
 public:
  explicit LinesLook(const LinesLookParameters& parameters) : parameters_(parameters) {}
  std::string name() const override { return "lines"; }
  std::vector<std::string> layer_names() const override { return {"fill"}; }
  // One stage: the flat fill under the lines (the lines are drawn after the tiles).
  std::vector<std::string> stage_names() const override { return {"fill"}; }
  void shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const override;

 private:
  LinesLookParameters parameters_;
};

std::unique_ptr<Look> create_lines_look(const Parameters& params);

// The lines look's own keys (its `lines` are every look's line layer).
const ParameterTable& lines_look_parameter_table();

}  // namespace limner
