// The image-space passes that finish a frame (issue 13; docs/watercolor.md
// § Paper and media): after ray tracing, over full-frame buffers, the media
// effects of every watercolor layer (wobble, bleeding, edge darkening,
// granulation, dry brush, overlaps) act on the layers' pigment thickness, the layers
// are mixed again by Kubelka–Munk from the paper (with its grain and relief)
// upward, and the paper is put behind everything as the output's alpha
// choice asks. Every buffer is a pure function of the whole frame, so the
// result does not depend on tiles, threads, or whether `render` or `serve`
// made it.
//
// The tile loop's colour is kept exactly where nothing changes: each pixel
// gets coverage × (KM(thickness after the effects, paper with relief) −
// KM(thickness as traced, flat paper)) added, so with every effect at 0 and
// flat paper the added term is exactly 0.
#pragma once

#include "core/preparation_cache.h"
#include "io/image_buffer.h"
#include "look/layer_effects.h"
#include "media/pass_clock.h"
#include "scene/scene_desc.h"

#include <string>
#include <vector>

namespace limner {

struct MediaFrame {
  const RenderSettings* settings = nullptr;  // paper, paper_sheet, background, effects
  float background_alpha = 0.0f;             // resolved (RenderSettings::background_alpha)
  float pixel_scale = 1.0f;                  // pixels of the scene's image size per pixel of this one
  // By object index (the film's objectid − 1): the media layers of its look, empty for none.
  std::vector<std::vector<MediaLayer>> object_layers;
  int solo_layer = -1;  // RenderOptions::solo_layer: only this layer is mixed
  std::vector<PassTime>* pass_seconds = nullptr;  // when set, each pass's time is added there (media/pass_clock.h)
  // Where the image-space noise (paper, wobble) is kept between renders:
  // the render's cache (kinds "paper", "wobble"); null: made for this frame.
  PreparationCache* cache = nullptr;
};

// The most media layers any object has (0: the passes have nothing to do).
int media_layer_count(const MediaFrame& frame);

// What the passes read from the film besides R, G, B, A: Z, objectid,
// layerN.thickness for N < the layer count, and layerN.control.<effect>
// where some object's paint of layer N has that effect driven by a control.
std::vector<std::string> media_input_aovs(const MediaFrame& frame);

// The AOVs the passes can write: paper.height, paper.shade, and per layer N
// layerN.edge (edge darkening's weight), layerN.granulation (its factor),
// layerN.dry_brush (1 where the paper is left bare), layerN.bleeding (the
// thickness bleeding added or took), layerN.pigment (the thickness mixed),
// layerN.overlap (the thickness of a neighbouring wash that runs over this pixel).
std::vector<std::string> media_aov_names(int layer_count);

// Runs the passes on `film` (channels R, G, B, A premultiplied, the inputs
// above, and any media AOV channels to fill) when the scene's effects are on
// and some object has media layers or the paper has grain; then composites
// the background (the paper, with its relief when effects are on) behind
// everything with background_alpha. Nothing else in the film changes.
void finish_media_frame(ImageBuffer& film, const MediaFrame& frame);

// Its two halves, for a caller that drops the passes' input channels in
// between (the background then streams a narrower image): the passes and the
// paper AOVs on `film`, then the background on `image` (R, G, B, A first, the
// same size), which may be the film itself.
void run_media_passes(ImageBuffer& film, const MediaFrame& frame);
void composite_background(ImageBuffer& image, const MediaFrame& frame);

}  // namespace limner
