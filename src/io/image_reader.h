// Reading an image file (PNG, JPEG, TIFF, OpenEXR) into floats, through the
// format libraries themselves (libpng, libjpeg-turbo, libtiff, OpenEXR). The
// format comes from the file's first bytes, not its name, so a misnamed file
// still reads. Used for brush images and textures.
#pragma once

#include "core/error.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace limner {

struct DecodedImage {
  int width = 0, height = 0, channels = 0;
  // Row-major, top row first, `channels` values per pixel, values as stored:
  // integer formats normalised to [0, 1] (no sRGB decoding, no alpha
  // (un)premultiplication), floats as they are.
  std::vector<float> pixels;
  // 8/16-bit PNG, JPEG, TIFF: true (their values are sRGB-encoded);
  // float TIFF and OpenEXR: false (linear).
  bool srgb_encoded = false;
  // One name per channel: "Y", "Y A", "R G B", "R G B A" for integer formats;
  // for OpenEXR R, G, B, A (or Y, A) first where present, then the others in
  // the file's (alphabetical) order, e.g. "N.X".
  std::vector<std::string> channel_names;
  // Text the file carries: PNG tEXt/iTXt, OpenEXR string attributes, TIFF's
  // Software/ImageDescription/DateTime, JPEG comments of the form key=value.
  std::map<std::string, std::string> metadata;

  // Index of a channel by name, −1 if absent.
  int channel_index(const std::string& name) const;
  float at(int x, int y, int channel) const {
    return pixels[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(channel)];
  }
};

// Images above this many pixels are refused before anything is allocated (a
// small file can declare a huge image).
inline constexpr std::int64_t kMaxDecodedPixels = std::int64_t(16384) * 16384;

// Reads `path`. A missing file, a folder or other non-regular file, an
// unknown format, a damaged or truncated file, or one larger than
// kMaxDecodedPixels is a BadInput error at `where`: "cannot read WHAT 'path':
// reason", WHAT being `what` (e.g. "brush image").
DecodedImage read_image_file(const std::filesystem::path& path, const SourceLocation& where,
                             const std::string& what = "image");

// The same from bytes already in memory; `shown` names them in errors
// ("image 'paper.png'").
DecodedImage decode_image(std::span<const unsigned char> bytes, const std::string& shown,
                          const SourceLocation& where);

// For the format decoders (io/*_format.cpp):
// "cannot read SHOWN: reason" as a BadInput error at `where`.
[[noreturn]] void throw_unreadable_image(const SourceLocation& where, const std::string& shown,
                                         const std::string& reason);
// Refuses an empty image or one above kMaxDecodedPixels, before allocation.
void check_decoded_size(std::int64_t width, std::int64_t height, int channels,
                        const std::string& shown, const SourceLocation& where);
// "Y", "Y A", "R G B", "R G B A" for 1…4 channels; "C4", "C5", … beyond.
std::vector<std::string> integer_channel_names(int channels);

}  // namespace limner
