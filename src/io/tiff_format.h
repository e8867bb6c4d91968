// TIFF through libtiff, in memory (the caller writes or reads the file).
#pragma once

#include "core/error.h"
#include "io/image_reader.h"

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace limner {

bool has_tiff_signature(std::span<const unsigned char> bytes);

// 16-bit RGBA (`rgba` holds width·height·4 values, top row first), alpha an
// unassociated extra sample, Deflate ("zip") compression with horizontal
// prediction. Of `metadata`, the keys TIFF has tags for are kept: Software,
// DateTime, ImageDescription, Artist, Copyright, DocumentName, HostComputer.
// No time stamp unless DateTime is given. A libtiff failure is a
// RenderFailure at `where`.
std::vector<unsigned char> encode_tiff(int width, int height, std::span<const std::uint16_t> rgba,
                                       const std::map<std::string, std::string>& metadata,
                                       const SourceLocation& where);

// 8/16-bit integer and 32-bit float, grey or RGB, with or without alpha, in
// strips: values as stored. Anything else libtiff reads (palette, YCbCr,
// CMYK, tiles, 1/4-bit) comes through its RGBA interface as 8-bit RGBA. A
// damaged file is a BadInput error at `where` naming `shown`.
DecodedImage decode_tiff(std::span<const unsigned char> bytes, const std::string& shown,
                         const SourceLocation& where);

}  // namespace limner
