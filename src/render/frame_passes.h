// What render_image does around its tile loop for the image-space passes
// (media/media_passes.h): which extra AOVs the film must carry for them, and
// after the loop the passes themselves, the background, and the film cut
// back to the channels that were asked for. Runs inside render_image, so
// `render` and `serve` give the same pixels.
#pragma once

#include "media/media_passes.h"
#include "render/render_scene.h"
#include "render/renderer.h"

#include <string>
#include <vector>

namespace limner {

struct FramePlan {
  MediaFrame media;
  std::vector<std::string> film_aovs;    // for the tile loop's film: asked for plus the passes' inputs
  std::vector<std::string> media_aovs;   // asked-for AOVs only the passes write
  bool extra_inputs = false;             // whether film_aovs holds some not asked for
};

// The media AOVs the scene can give (for --help, errors and the preview's list).
std::vector<std::string> frame_pass_aov_names(const RenderScene& scene);

// A = 1 (opaque paper) by default when an object has a painted look (not phong).
float resolved_background_alpha(const RenderScene& scene);

FramePlan plan_frame(const RenderScene& scene, const RenderOptions& options, const RenderSettings& settings);

// Runs the passes on `film` and returns the image with the channels asked for:
// R, G, B, A, then options.aovs in their order.
ImageBuffer finish_frame(ImageBuffer film, const FramePlan& plan, const std::vector<std::string>& channel_names);

}  // namespace limner
