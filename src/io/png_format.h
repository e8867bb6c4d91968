// PNG through libpng, in memory (the caller writes or reads the file).
#pragma once

#include "core/error.h"
#include "io/image_reader.h"

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace limner {

bool has_png_signature(std::span<const unsigned char> bytes);

// 8-bit RGBA (`rgba` holds width·height·4 values, top row first), an sRGB
// chunk, and each `text` entry as a tEXt chunk (iTXt when it is not plain
// ASCII). No time stamp. A libpng failure is a RenderFailure at `where`.
std::vector<unsigned char> encode_png(int width, int height, std::span<const std::uint8_t> rgba,
                                      const std::map<std::string, std::string>& text,
                                      const SourceLocation& where);

// Any PNG: palette and low bit depths expanded, transparency chunks become
// alpha, 16-bit kept. A damaged file is a BadInput error at `where` naming `shown`.
DecodedImage decode_png(std::span<const unsigned char> bytes, const std::string& shown,
                        const SourceLocation& where);

}  // namespace limner
