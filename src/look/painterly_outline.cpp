// The painterly look's second stage, the outline (Pal 2004, ch. IV, Fig. 21):
// a dark band where V·N is below a threshold plus noise, near a silhouette;
// or, with `outline.source: "lines"`, the silhouette lines drawn as strokes
// over the image (painterly_outline_style), and nothing here.
#include "look/painterly_look.h"
#include "look/painterly_stages.h"

#include <algorithm>
#include <cmath>

namespace limner {

bool PainterlyLook::outline(const ShadingPoint& point, std::span<const LightSample> lights, PainterlyShading& shading,
                            ShadeResult& result) const {
  (void)lights;
  const PainterlyParameters& p = parameters_;
  float outline_threshold = p.outline.threshold;
  if (p.outline.source == EdgeSource::Normal && p.outline.noise > 0.0f && p.outline.opacity > 0.0f &&
      std::abs(shading.V_dot_N - outline_threshold) < p.outline.noise)
    outline_threshold += p.outline.noise * (2.0f * outline_noise_.evaluate(shading.noise_point) - 1.0f);
  // With `source: "lines"` the outline is the silhouette strokes drawn over the image (painterly_outline_style).
  const bool normal_outline = p.outline.source == EdgeSource::Normal && p.outline.opacity > 0.0f;
  const float outline_alpha =
      normal_outline && shading.V_dot_N < outline_threshold && near_silhouette(point, shading) ? p.outline.opacity : 0.0f;
  shading.outline_layer = PaintLayer{shading.cued(p.outline.color, p.depth_cue.color), outline_alpha};
  // Under the strokes, or (compositing) above them.
  if (!p.outline.above_strokes || p.compositing == Compositing::KubelkaMunk) result.stack.layers.push_back(shading.outline_layer);
  result.write(slots_.outline_alpha, outline_alpha);
  result.write(slots_.outline_color, shading.outline_layer.color);
  return true;
}

LineStyle painterly_outline_style(const PainterlyParameters& parameters) {
  const OutlineParameters& outline = parameters.outline;
  LineStyle style;
  for (LineTypeStyle& type : style.types) type.enabled = false;
  LineTypeStyle& silhouette = style.types[int(LineType::Silhouette) - 1];
  silhouette.enabled = true;
  silhouette.width = outline.width;
  silhouette.color = outline.color;
  silhouette.opacity = outline.opacity;
  // V·N < threshold ± noise: the band's width varies by about ± noise/threshold of itself.
  style.width_noise = outline.threshold > 0.0f ? std::min(outline.noise / outline.threshold, 2.0f) : 0.0f;
  style.width_noise_scale = outline.noise_scale;
  style.compositing = LineCompositing::Blend;
  return style;
}

}  // namespace limner
