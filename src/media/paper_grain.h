// The paper's grain: a height field over the image, and the paper's own
// shading under its light (issue 13 "Paper"; docs/watercolor.md § Paper).
// The paper is the sheet the picture is painted on, so it lives in image
// space: its height at a pixel depends only on the pixel (in the scene's
// image size), never on the camera or the objects, and it stays put while
// they move. Procedural grain is fractal Perlin noise (Perlin 2002) in the
// image plane, features of grain_size pixels; an image file is tiled over
// the pixels instead, one texel per pixel. The relief is the height field lit
// as a bump map: shade = 1 + relief·((n·l)/l_z − 1), n the height field's
// normal, l the paper's light, so flat paper (or relief 0) has shade 1.
#pragma once

#include "core/preparation_cache.h"
#include "scene/scene_desc.h"

#include <memory>

#include <vector>

namespace limner {

struct PaperField {
  int width = 0, height = 0;
  std::vector<float> height_field;  // h in [0, 1] per pixel, row-major, top row first
  std::vector<float> shade;         // the paper's relief shading per pixel, ≥ 0

  float height_at(int x, int y) const { return height_field[size_t(y) * width + x]; }
  float shade_at(int x, int y) const { return shade[size_t(y) * width + x]; }
};

// The paper of `sheet` for an image of width×height pixels, each
// `pixel_scale` pixels of the scene's image size (a preview at half the
// resolution has 2), so every level shows the same sheet. Deterministic.
// Kept in `cache` (kind "paper", by the sheet's values and the size) when it
// is not null: the paper is the same in every frame and every preview level.
// An unreadable grain image is a BadInput error at its location.
std::shared_ptr<const PaperField> paper_field(const PaperDesc& sheet, int width, int height, float pixel_scale,
                                              PreparationCache* cache = nullptr);

}  // namespace limner
