// JPEG through libjpeg(-turbo), in memory (the caller writes or reads the file).
#pragma once

#include "core/error.h"
#include "io/image_reader.h"

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace limner {

bool has_jpeg_signature(std::span<const unsigned char> bytes);

// Baseline JFIF of 8-bit sRGB `rgb` (width·height·3 values, top row first) at
// `quality` (1–100), chroma not subsampled (4:4:4: thin coloured strokes keep
// their colour), optimised Huffman tables; each `comments` entry as a COM
// marker "key=value". A libjpeg failure is a RenderFailure at `where`.
std::vector<unsigned char> encode_jpeg(int width, int height, std::span<const std::uint8_t> rgb,
                                       int quality, const std::map<std::string, std::string>& comments,
                                       const SourceLocation& where);

// Greyscale (1 channel) or colour (3 channels, RGB) JPEG; CMYK is refused. A
// damaged or truncated file is a BadInput error at `where` naming `shown`.
DecodedImage decode_jpeg(std::span<const unsigned char> bytes, const std::string& shown,
                         const SourceLocation& where);

}  // namespace limner
