#include "io/png_format.h"

#include <png.h>

#include <algorithm>
#include <bit>
#include <csetjmp>
#include <cstring>

namespace limner {

namespace {

// libpng reports errors through a callback that must not return; it longjmps
// back to the setjmp in encode/decode_rows, which touch only objects owned by
// their callers, so no C++ destructor is skipped. Warnings are dropped:
// library code never prints.
struct PngStatus {
  std::string message;
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  static_cast<PngStatus*>(png_get_error_ptr(png))->message = message ? message : "libpng error";
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

struct MemoryReader {
  std::span<const unsigned char> bytes;
  size_t position = 0;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t count) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (count > reader->bytes.size() - reader->position) png_error(png, "the file ends early (truncated)");
  std::memcpy(out, reader->bytes.data() + reader->position, count);
  reader->position += count;
}

void append_to_memory(png_structp png, png_bytep data, png_size_t count) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + count);
}

void flush_nothing(png_structp) {}

bool plain_ascii(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return c >= 32 && c < 127; });
}

bool encode_rows(png_structp png, png_infop info, int width, int height,
                 std::span<const std::uint8_t> rgba, std::vector<png_text>& texts,
                 std::vector<png_bytep>& rows, std::vector<unsigned char>& out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &out, append_to_memory, flush_nothing);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (!texts.empty()) png_set_text(png, info, texts.data(), int(texts.size()));
  for (int y = 0; y < height; ++y)
    rows[size_t(y)] = const_cast<png_bytep>(rgba.data() + size_t(y) * size_t(width) * 4);
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

bool decode_rows(png_structp png, png_infop info, png_infop end_info, MemoryReader& reader,
                 DecodedImage& image, std::vector<unsigned char>& raw, std::vector<png_bytep>& rows,
                 PngStatus& status) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, &reader, read_from_memory);
  png_read_info(png, info);
  png_uint_32 width = 0, height = 0;
  int depth = 0, colour_type = 0;
  png_get_IHDR(png, info, &width, &height, &depth, &colour_type, nullptr, nullptr, nullptr);
  if (std::int64_t(width) * std::int64_t(height) > kMaxDecodedPixels) {
    status.message = "larger than the " + std::to_string(kMaxDecodedPixels) + " pixels limner reads";
    return false;
  }
  png_set_expand(png);  // palette → RGB, 1/2/4-bit grey → 8-bit, tRNS → alpha
  if (depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int channels = png_get_channels(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  const bool sixteen = png_get_bit_depth(png, info) == 16;
  raw.resize(row_bytes * height);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = raw.data() + size_t(y) * row_bytes;
  png_read_image(png, rows.data());
  png_read_end(png, end_info);

  image.width = int(width), image.height = int(height), image.channels = channels;
  image.pixels.resize(size_t(width) * height * size_t(channels));
  const size_t count = image.pixels.size();
  if (sixteen) {
    for (size_t i = 0; i < count; ++i) {
      std::uint16_t value;
      std::memcpy(&value, raw.data() + 2 * i, 2);
      image.pixels[i] = float(value) / 65535.0f;
    }
  } else {
    for (size_t i = 0; i < count; ++i) image.pixels[i] = float(raw[i]) / 255.0f;
  }
  for (png_infop source : {info, end_info}) {
    png_textp text = nullptr;
    int text_count = 0;
    png_get_text(png, source, &text, &text_count);
    for (int i = 0; i < text_count; ++i)
      if (text[i].key && text[i].text) image.metadata[text[i].key] = text[i].text;
  }
  return true;
}

}  // namespace

bool has_png_signature(std::span<const unsigned char> bytes) {
  return bytes.size() >= 8 && png_sig_cmp(bytes.data(), 0, 8) == 0;
}

std::vector<unsigned char> encode_png(int width, int height, std::span<const std::uint8_t> rgba,
                                      const std::map<std::string, std::string>& text,
                                      const SourceLocation& where) {
  PngStatus status;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &status, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  std::vector<unsigned char> out;
  std::vector<png_bytep> rows(size_t(std::max(height, 0)));
  // libpng keeps char pointers into these strings until the write ends.
  std::vector<std::string> keys, values;
  keys.reserve(text.size()), values.reserve(text.size());
  std::vector<png_text> texts;
  for (const auto& [key, value] : text) {
    // A keyword is 1–79 Latin-1 characters (PNG §11.3.4.2); longer ones are cut.
    keys.push_back(key.substr(0, 79));
    values.push_back(value);
    png_text entry{};
    entry.compression = plain_ascii(value) ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
    entry.key = keys.back().data();
    entry.text = values.back().data();
    entry.text_length = values.back().size();
    if (entry.compression == PNG_ITXT_COMPRESSION_NONE) entry.itxt_length = values.back().size(), entry.text_length = 0;
    texts.push_back(entry);
  }
  const bool ok = info && size_t(width) * size_t(height) * 4 == rgba.size() &&
                  encode_rows(png, info, width, height, rgba, texts, rows, out);
  png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
  if (!ok)
    throw Error(ErrorKind::RenderFailure, where,
                "cannot write png image: " + (status.message.empty() ? std::string("libpng could not start") : status.message));
  return out;
}

DecodedImage decode_png(std::span<const unsigned char> bytes, const std::string& shown,
                        const SourceLocation& where) {
  PngStatus status;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &status, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  png_infop end_info = info ? png_create_info_struct(png) : nullptr;
  MemoryReader reader{bytes, 0};
  DecodedImage image;
  std::vector<unsigned char> raw;
  std::vector<png_bytep> rows;
  const bool ok = end_info && decode_rows(png, info, end_info, reader, image, raw, rows, status);
  png_destroy_read_struct(png ? &png : nullptr, info ? &info : nullptr, end_info ? &end_info : nullptr);
  if (!ok) throw_unreadable_image(where, shown, status.message.empty() ? "libpng could not start" : status.message);
  image.srgb_encoded = true;
  image.channel_names = integer_channel_names(image.channels);
  return image;
}

}  // namespace limner
