#include "io/tiff_format.h"

#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>

namespace limner {

namespace {

// A TIFF in memory: read from `source`, or written into `target`.
struct TiffMemory {
  std::span<const unsigned char> source;
  std::vector<unsigned char>* target = nullptr;
  toff_t position = 0;

  toff_t size() const { return target ? toff_t(target->size()) : toff_t(source.size()); }
  const unsigned char* data() const { return target ? target->data() : source.data(); }
};

tmsize_t memory_read(thandle_t handle, void* out, tmsize_t count) {
  auto* memory = static_cast<TiffMemory*>(handle);
  if (count < 0 || memory->position >= memory->size()) return 0;
  const tmsize_t available = tmsize_t(std::min<toff_t>(toff_t(count), memory->size() - memory->position));
  std::memcpy(out, memory->data() + memory->position, size_t(available));
  memory->position += toff_t(available);
  return available;
}

tmsize_t memory_write(thandle_t handle, void* data, tmsize_t count) {
  auto* memory = static_cast<TiffMemory*>(handle);
  if (!memory->target || count < 0) return -1;
  const toff_t end = memory->position + toff_t(count);
  if (end > memory->target->size()) memory->target->resize(size_t(end));
  std::memcpy(memory->target->data() + memory->position, data, size_t(count));
  memory->position = end;
  return count;
}

toff_t memory_seek(thandle_t handle, toff_t offset, int whence) {
  auto* memory = static_cast<TiffMemory*>(handle);
  const toff_t base = whence == SEEK_CUR ? memory->position : whence == SEEK_END ? memory->size() : 0;
  memory->position = base + offset;
  return memory->position;
}

int memory_close(thandle_t) { return 0; }
toff_t memory_size(thandle_t handle) { return static_cast<TiffMemory*>(handle)->size(); }

int memory_map(thandle_t handle, void** base, toff_t* size) {
  auto* memory = static_cast<TiffMemory*>(handle);
  if (memory->target) return 0;
  *base = const_cast<unsigned char*>(memory->source.data());
  *size = memory->source.size();
  return 1;
}

void memory_unmap(thandle_t, void*, toff_t) {}

// libtiff's messages go to the handle's own handlers, not to stderr (library
// code never prints): errors are kept, warnings dropped.
int keep_error(TIFF*, void* user_data, const char* module, const char* format, va_list arguments) {
  auto* message = static_cast<std::string*>(user_data);
  char text[1024];
  std::vsnprintf(text, sizeof text, format, arguments);
  if (message->empty()) *message = (module && *module ? std::string(module) + ": " : std::string()) + text;
  return 1;
}

int drop_warning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

struct TiffCloser {
  void operator()(TIFF* tiff) const { TIFFClose(tiff); }
};
using TiffHandle = std::unique_ptr<TIFF, TiffCloser>;

TiffHandle open_in_memory(TiffMemory& memory, const char* mode, std::string& message) {
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options, keep_error, &message);
  TIFFOpenOptionsSetWarningHandlerExtR(options, drop_warning, nullptr);
  TIFF* tiff = TIFFClientOpenExt("memory", mode, &memory, memory_read, memory_write, memory_seek,
                                 memory_close, memory_size, memory_map, memory_unmap, options);
  TIFFOpenOptionsFree(options);
  return TiffHandle(tiff);
}

// The metadata keys with a TIFF tag of their own.
constexpr std::pair<const char*, ttag_t> kTextTags[] = {
    {"Software", TIFFTAG_SOFTWARE},         {"DateTime", TIFFTAG_DATETIME},
    {"ImageDescription", TIFFTAG_IMAGEDESCRIPTION}, {"Artist", TIFFTAG_ARTIST},
    {"Copyright", TIFFTAG_COPYRIGHT},       {"DocumentName", TIFFTAG_DOCUMENTNAME},
    {"HostComputer", TIFFTAG_HOSTCOMPUTER}};

constexpr std::uint32_t kRowsPerStrip = 32;

// The fast path: strips, contiguous samples, grey or RGB, 8/16-bit unsigned or 32-bit float.
bool read_scanlines(TIFF* tiff, DecodedImage& image, std::string& message) {
  std::uint16_t bits = 0, samples = 0, photometric = 0, planar = PLANARCONFIG_CONTIG,
                format = SAMPLEFORMAT_UINT;
  TIFFGetFieldDefaulted(tiff, TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_PLANARCONFIG, &planar);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLEFORMAT, &format);
  if (!TIFFGetField(tiff, TIFFTAG_PHOTOMETRIC, &photometric)) return false;
  const bool integer = format == SAMPLEFORMAT_UINT && (bits == 8 || bits == 16);
  const bool real = format == SAMPLEFORMAT_IEEEFP && bits == 32;
  const bool layout = !TIFFIsTiled(tiff) && planar == PLANARCONFIG_CONTIG && samples >= 1 &&
                      ((photometric == PHOTOMETRIC_MINISBLACK && samples <= 2) ||
                       (photometric == PHOTOMETRIC_RGB && samples >= 3 && samples <= 4));
  if (!(integer || real) || !layout) return false;
  image.channels = samples;
  image.srgb_encoded = integer;
  const size_t row_values = size_t(image.width) * samples;
  std::vector<unsigned char> row(size_t(TIFFScanlineSize(tiff)));
  if (row.size() < row_values * (bits / 8)) {
    message = "scanline smaller than its pixels";
    return true;  // handled, with an error
  }
  image.pixels.resize(row_values * size_t(image.height));
  for (int y = 0; y < image.height; ++y) {
    if (TIFFReadScanline(tiff, row.data(), std::uint32_t(y), 0) < 0) {
      if (message.empty()) message = "cannot read row " + std::to_string(y);
      return true;
    }
    float* out = image.pixels.data() + size_t(y) * row_values;
    for (size_t i = 0; i < row_values; ++i) {
      if (bits == 8) {
        out[i] = float(row[i]) / 255.0f;
      } else if (bits == 16) {
        std::uint16_t value;
        std::memcpy(&value, row.data() + 2 * i, 2);
        out[i] = float(value) / 65535.0f;
      } else {
        std::memcpy(&out[i], row.data() + 4 * i, 4);
      }
    }
  }
  return true;
}

void read_through_rgba(TIFF* tiff, DecodedImage& image, std::string& message) {
  std::vector<std::uint32_t> packed(size_t(image.width) * size_t(image.height));
  if (!TIFFReadRGBAImageOriented(tiff, std::uint32_t(image.width), std::uint32_t(image.height),
                                 packed.data(), ORIENTATION_TOPLEFT, 1)) {
    if (message.empty()) message = "libtiff cannot decode this kind of TIFF";
    return;
  }
  image.channels = 4;
  image.srgb_encoded = true;
  image.pixels.resize(packed.size() * 4);
  for (size_t i = 0; i < packed.size(); ++i) {
    image.pixels[4 * i + 0] = float(TIFFGetR(packed[i])) / 255.0f;
    image.pixels[4 * i + 1] = float(TIFFGetG(packed[i])) / 255.0f;
    image.pixels[4 * i + 2] = float(TIFFGetB(packed[i])) / 255.0f;
    image.pixels[4 * i + 3] = float(TIFFGetA(packed[i])) / 255.0f;
  }
}

}  // namespace

bool has_tiff_signature(std::span<const unsigned char> bytes) {
  if (bytes.size() < 4) return false;
  const bool little = bytes[0] == 'I' && bytes[1] == 'I' && (bytes[2] == 42 || bytes[2] == 43) && bytes[3] == 0;
  const bool big = bytes[0] == 'M' && bytes[1] == 'M' && bytes[2] == 0 && (bytes[3] == 42 || bytes[3] == 43);
  return little || big;
}

std::vector<unsigned char> encode_tiff(int width, int height, std::span<const std::uint16_t> rgba,
                                       const std::map<std::string, std::string>& metadata,
                                       const SourceLocation& where) {
  std::vector<unsigned char> out;
  std::string message;
  auto fail = [&](const std::string& what) {
    throw Error(ErrorKind::RenderFailure, where,
                "cannot write tiff image: " + what + (message.empty() ? "" : " (" + message + ")"));
  };
  if (width <= 0 || height <= 0 || size_t(width) * size_t(height) * 4 != rgba.size()) fail("no pixels");
  TiffMemory memory{{}, &out, 0};
  TiffHandle tiff = open_in_memory(memory, "w", message);
  if (!tiff) fail("libtiff could not start");
  const std::uint16_t extra[] = {EXTRASAMPLE_UNASSALPHA};
  bool ok = TIFFSetField(tiff.get(), TIFFTAG_IMAGEWIDTH, std::uint32_t(width)) &&
            TIFFSetField(tiff.get(), TIFFTAG_IMAGELENGTH, std::uint32_t(height)) &&
            TIFFSetField(tiff.get(), TIFFTAG_SAMPLESPERPIXEL, std::uint16_t(4)) &&
            TIFFSetField(tiff.get(), TIFFTAG_BITSPERSAMPLE, std::uint16_t(16)) &&
            TIFFSetField(tiff.get(), TIFFTAG_SAMPLEFORMAT, std::uint16_t(SAMPLEFORMAT_UINT)) &&
            TIFFSetField(tiff.get(), TIFFTAG_PHOTOMETRIC, std::uint16_t(PHOTOMETRIC_RGB)) &&
            TIFFSetField(tiff.get(), TIFFTAG_PLANARCONFIG, std::uint16_t(PLANARCONFIG_CONTIG)) &&
            TIFFSetField(tiff.get(), TIFFTAG_ORIENTATION, std::uint16_t(ORIENTATION_TOPLEFT)) &&
            TIFFSetField(tiff.get(), TIFFTAG_EXTRASAMPLES, std::uint16_t(1), extra) &&
            TIFFSetField(tiff.get(), TIFFTAG_COMPRESSION, std::uint16_t(COMPRESSION_ADOBE_DEFLATE)) &&
            TIFFSetField(tiff.get(), TIFFTAG_PREDICTOR, std::uint16_t(PREDICTOR_HORIZONTAL)) &&
            TIFFSetField(tiff.get(), TIFFTAG_ROWSPERSTRIP, kRowsPerStrip);
  for (const auto& [key, tag] : kTextTags) {
    const auto found = metadata.find(key);
    if (ok && found != metadata.end()) ok = TIFFSetField(tiff.get(), tag, found->second.c_str());
  }
  if (!ok) fail("cannot set its tags");
  const size_t row_values = size_t(width) * 4;
  // libtiff encodes in place (the predictor), so each strip goes through a copy.
  std::vector<std::uint16_t> strip;
  for (std::uint32_t first = 0, index = 0; first < std::uint32_t(height); first += kRowsPerStrip, ++index) {
    const std::uint32_t rows = std::min<std::uint32_t>(kRowsPerStrip, std::uint32_t(height) - first);
    strip.assign(rgba.begin() + std::ptrdiff_t(first * row_values),
                 rgba.begin() + std::ptrdiff_t((first + rows) * row_values));
    if (TIFFWriteEncodedStrip(tiff.get(), index, strip.data(), tmsize_t(strip.size() * 2)) < 0)
      fail("cannot encode strip " + std::to_string(index));
  }
  if (!TIFFWriteDirectory(tiff.get())) fail("cannot write its directory");
  tiff.reset();
  if (!message.empty()) fail("libtiff reported an error");
  return out;
}

DecodedImage decode_tiff(std::span<const unsigned char> bytes, const std::string& shown,
                         const SourceLocation& where) {
  std::string message;
  TiffMemory memory{bytes, nullptr, 0};
  TiffHandle tiff = open_in_memory(memory, "r", message);
  if (!tiff) throw_unreadable_image(where, shown, message.empty() ? "not a TIFF libtiff can open" : message);
  std::uint32_t width = 0, height = 0;
  TIFFGetField(tiff.get(), TIFFTAG_IMAGEWIDTH, &width);
  TIFFGetField(tiff.get(), TIFFTAG_IMAGELENGTH, &height);
  check_decoded_size(width, height, 4, shown, where);
  DecodedImage image;
  image.width = int(width), image.height = int(height);
  if (!read_scanlines(tiff.get(), image, message)) read_through_rgba(tiff.get(), image, message);
  if (!message.empty()) throw_unreadable_image(where, shown, message);
  for (const auto& [key, tag] : kTextTags) {
    const char* text = nullptr;
    if (TIFFGetField(tiff.get(), tag, &text) && text) image.metadata[key] = text;
  }
  image.channel_names = integer_channel_names(image.channels);
  return image;
}

}  // namespace limner
