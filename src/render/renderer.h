// The tile renderer: camera rays per pixel sample, shading by each object's
// look, compositing over the paper, and AOVs, accumulated into a film of
// named channels. Tiles run in parallel with TBB; every pixel depends only on
// its own samples, so the bytes are the same for any thread count.
#pragma once

#include "io/image_buffer.h"
#include "media/pass_clock.h"
#include "render/render_scene.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace limner {

// More threads than any machine has cores: beyond it TBB's arena fails
// (65537 threads crashed its teardown), and oversubscription never helps.
inline constexpr int kMaxRenderThreads = 1024;

struct RenderOptions {
  int threads = 0;       // 0 = all cores, at most kMaxRenderThreads
  uint32_t frame = 0;    // seeds the samples together with render.seed
  std::vector<std::string> aovs;  // AOV names asked for (N, P, Z, uv, objectid, or a look's)
  // Called from worker threads with the number of pixels finished since the last call.
  std::function<void(int64_t pixels)> on_progress;
  int tile_size = 32;
  // Another image size or sample count than the scene's (0 = the scene's): the
  // preview server's low-resolution levels. The camera keeps its framing.
  int width = 0, height = 0, spp = 0;
  // Polled before each tile; once it returns true the render stops and
  // render_image throws RenderCancelled (a newer edit made it stale).
  std::function<bool()> cancelled;
  // >= 0: only this layer of every object's paint stack is composited over the
  // paper (a layer breakdown, Lum & Ma 2001 Fig. 5, Pal 2004 Fig. 19); a stack
  // with fewer layers leaves bare paper.
  int solo_layer = -1;
  // For the `motion` AOV: the same scene at the frame before and after (null:
  // that direction's motion is 0). Objects are matched by index and triangles
  // by index, so they must be the same scene evaluated at other times.
  const RenderScene* previous_frame = nullptr;
  const RenderScene* next_frame = nullptr;
  // Camera rays (and their opaque shadow rays) traced as Embree packets of
  // this many rays: 0 the widest this CPU traces natively, 1 one ray at a
  // time, or 4, 8, 16. The image is the same byte for byte whichever.
  int ray_packet_width = 0;
};

// Thrown by render_image when RenderOptions::cancelled said so.
struct RenderCancelled : std::exception {
  const char* what() const noexcept override { return "render cancelled"; }
};

struct RenderStats {
  double seconds = 0.0;
  uint64_t camera_rays = 0;
  uint64_t shadow_rays = 0;
  std::vector<PassTime> pass_seconds;  // the image-space passes after the tile loop, by pass (media/pass_clock.h)
};

// The AOVs the renderer itself provides.
std::vector<AovChannel> builtin_aov_channels();
// Every AOV name the scene can give (built-in and its looks'), for --help and errors.
std::vector<std::string> available_aov_names(const RenderScene& scene);
// Throws BadInput (at `where`) for an AOV name neither the renderer nor any look provides.
void check_aov_names(const RenderScene& scene, const std::vector<std::string>& names, const SourceLocation& where);

// Channels: R, G, B, A (linear, premultiplied by coverage), then the AOVs asked
// for (those only the media passes write last). After the tile loop the
// image-space media passes and the background run (render/frame_passes.h).
ImageBuffer render_image(const RenderScene& scene, const RenderOptions& options, RenderStats* stats = nullptr);

// The benchmark's baseline: exactly the camera and shadow rays render_image
// traces, and nothing else (no shading, no film). Returns the number of hits.
uint64_t trace_visibility_only(const RenderScene& scene, const RenderOptions& options, RenderStats* stats = nullptr);

}  // namespace limner
