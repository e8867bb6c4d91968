// A look with feature lines: any look wrapped with the line style of its
// style's `lines` object (docs/lines.md). It paints exactly as the look it
// wraps; the renderer draws the lines over it (render/scene_lines.h).
#pragma once

#include "lines/line_style.h"
#include "look/look.h"

#include <memory>

namespace limner {

class LinedLook final : public Look {
 public:
  LinedLook(std::unique_ptr<Look> look, const LineStyle& style) : look_(std::move(look)), style_(style) {}

  std::string name() const override { return look_->name(); }
  std::vector<AovChannel> aov_channels() const override { return look_->aov_channels(); }
  std::vector<std::string> layer_names() const override { return look_->layer_names(); }
  std::vector<std::string> stage_names() const override { return look_->stage_names(); }
  void prepare(const PreparedObject& object) override { look_->prepare(object); }
  float silhouette_reach_pixels() const override { return look_->silhouette_reach_pixels(); }
  void shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const override {
    look_->shade(point, lights, result);
  }

  const LineStyle& line_style() const { return style_; }
  const Look& look() const { return *look_; }

 private:
  std::unique_ptr<Look> look_;
  LineStyle style_;
};

// The line style `look` draws with, or nullptr when it draws no lines.
inline const LineStyle* line_style_of(const Look* look) {
  const auto* lined = dynamic_cast<const LinedLook*>(look);
  return lined ? &lined->line_style() : nullptr;
}

}  // namespace limner
