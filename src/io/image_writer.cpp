#include "io/image_writer.h"

#include "io/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <system_error>
#include <vector>

namespace limner {

namespace {

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

std::string quoted(const std::filesystem::path& path) { return "\"" + path.string() + "\""; }

// Clamps to [0, 1]; NaN becomes 0 so a stray NaN sample cannot poison a quantised pixel.
float clamp_unit(float x) { return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; }

template <typename Integer>
Integer quantise(float unit, float maximum) {
  return Integer(std::lround(clamp_unit(unit) * maximum));
}

struct BeautyChannels {
  int r, g, b, a;  // a = −1: no alpha channel, coverage 1 everywhere
};

BeautyChannels beauty_channels(const ImageBuffer& image, const SourceLocation& where) {
  if (image.width() <= 0 || image.height() <= 0)
    throw Error(ErrorKind::RenderFailure, where,
                "cannot write an empty image (" + std::to_string(image.width()) + "x" +
                    std::to_string(image.height()) + ")");
  const BeautyChannels channels{image.channel_index("R"), image.channel_index("G"),
                                image.channel_index("B"), image.channel_index("A")};
  if (channels.r < 0 || channels.g < 0 || channels.b < 0)
    throw Error(ErrorKind::RenderFailure, where, "the image has no R, G, B channels to write");
  return channels;
}

// RGBA in [0, 1] for 8/16-bit files: un-premultiplied, sRGB-encoded colour
// (times A again when `associated`), linear alpha; the background where A = 0.
std::vector<float> encoded_rgba(const ImageBuffer& image, const BeautyChannels& channels,
                                const Rgb& background, bool associated) {
  const Rgb background_encoded = linear_to_srgb(background.unaryExpr(&clamp_unit));
  std::vector<float> encoded(size_t(image.width()) * size_t(image.height()) * 4);
  float* out = encoded.data();
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x, out += 4) {
      const float* pixel = image.pixel(x, y);
      const float coverage = channels.a >= 0 ? pixel[channels.a] : 1.0f;
      if (!(coverage > 0.0f)) {  // also catches a NaN coverage
        const Rgb colour = associated ? Rgb::Zero() : background_encoded;
        out[0] = colour[0], out[1] = colour[1], out[2] = colour[2], out[3] = 0.0f;
        continue;
      }
      const Rgb straight(pixel[channels.r] / coverage, pixel[channels.g] / coverage,
                         pixel[channels.b] / coverage);
      const float alpha = clamp_unit(coverage);
      Rgb colour = linear_to_srgb(straight.unaryExpr(&clamp_unit));
      if (associated) colour *= alpha;
      out[0] = colour[0], out[1] = colour[1], out[2] = colour[2], out[3] = alpha;
    }
  }
  return encoded;
}

template <typename Integer>
std::vector<Integer> quantised(const std::vector<float>& unit_values, float maximum) {
  std::vector<Integer> values(unit_values.size());
  std::transform(unit_values.begin(), unit_values.end(), values.begin(),
                 [maximum](float v) { return quantise<Integer>(v, maximum); });
  return values;
}

OIIO::ImageSpec spec_with_metadata(int width, int height, int channel_count, OIIO::TypeDesc type,
                                   const WriteOptions& options) {
  OIIO::ImageSpec spec(width, height, channel_count, type);
  spec.attribute("Software", "limner");
  for (const auto& [name, value] : options.metadata) spec.attribute(name, value);
  return spec;
}

// OpenImageIO stamps TIFF (DateTime) and OpenEXR (capDate) files with the
// current time unless given a DateTime, which would make identical renders
// differ; write the EXIF form for "unknown" (blanks but the colons) unless the
// caller gives one. PNG gets no time stamp either way.
void keep_time_out(OIIO::ImageSpec& spec, const WriteOptions& options) {
  if (!options.metadata.count("DateTime")) spec.attribute("DateTime", "    :  :     :  :  ");
}

// One OpenImageIO write into `file`; any failure becomes a RenderFailure at `where`.
void write_with_image_output(const char* format_name, const std::filesystem::path& file,
                             const OIIO::ImageSpec& spec, OIIO::TypeDesc data_type,
                             const void* data, const SourceLocation& where) {
  auto fail = [&](const std::string& detail) {
    throw Error(ErrorKind::RenderFailure, where,
                std::string("cannot write ") + format_name + " image: " + detail);
  };
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(format_name);
  if (!output) fail(OIIO::geterror());
  if (!output->open(file.string(), spec)) fail(output->geterror());
  if (!output->write_image(data_type, data)) {
    const std::string message = output->geterror();
    output->close();
    fail(message);
  }
  if (!output->close()) fail(output->geterror());
}

void write_png(const std::filesystem::path& file, const ImageBuffer& image,
               const WriteOptions& options, const SourceLocation& where) {
  const BeautyChannels channels = beauty_channels(image, where);
  const std::vector<std::uint8_t> pixels = quantised<std::uint8_t>(
      encoded_rgba(image, channels, options.background, !options.png_straight_alpha), 255.0f);
  OIIO::ImageSpec spec =
      spec_with_metadata(image.width(), image.height(), 4, OIIO::TypeDesc::UINT8, options);
  spec.alpha_channel = 3;
  spec.attribute("oiio:ColorSpace", "sRGB");
  // The values are already in their final form: stop OpenImageIO from
  // un-premultiplying them a second time.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  write_with_image_output("png", file, spec, OIIO::TypeDesc::UINT8, pixels.data(), where);
}

void write_tiff(const std::filesystem::path& file, const ImageBuffer& image,
                const WriteOptions& options, const SourceLocation& where) {
  const BeautyChannels channels = beauty_channels(image, where);
  const std::vector<std::uint16_t> pixels = quantised<std::uint16_t>(
      encoded_rgba(image, channels, options.background, false), 65535.0f);
  OIIO::ImageSpec spec =
      spec_with_metadata(image.width(), image.height(), 4, OIIO::TypeDesc::UINT16, options);
  spec.alpha_channel = 3;
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("oiio:UnassociatedAlpha", 1);  // written as an unassociated extra sample
  spec.attribute("compression", "zip");
  keep_time_out(spec, options);
  write_with_image_output("tiff", file, spec, OIIO::TypeDesc::UINT16, pixels.data(), where);
}

void write_exr(const std::filesystem::path& file, const ImageBuffer& image,
               const WriteOptions& options, const SourceLocation& where) {
  beauty_channels(image, where);
  OIIO::ImageSpec spec = spec_with_metadata(image.width(), image.height(), image.channel_count(),
                                            OIIO::TypeDesc::FLOAT, options);
  spec.channelnames = image.channel_names();
  spec.alpha_channel = image.channel_index("A");
  spec.z_channel = image.channel_index("Z");
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  keep_time_out(spec, options);
  write_with_image_output("openexr", file, spec, OIIO::TypeDesc::FLOAT, image.data().data(),
                          where);
}

}  // namespace

ImageFormat image_format_for(const std::filesystem::path& path, const SourceLocation& where) {
  const std::string extension = lowercase(path.extension().string());
  if (extension == ".png") return ImageFormat::Png;
  if (extension == ".exr") return ImageFormat::Exr;
  if (extension == ".tif" || extension == ".tiff") return ImageFormat::Tiff;
  const std::string shown = extension.empty() ? std::string("no extension")
                                              : "extension \"" + path.extension().string() + "\"";
  throw_input_error(where, "cannot write image " + quoted(path) + ": unsupported " + shown +
                               " (supported: .png, .exr, .tif, .tiff)");
}

void check_output_path(const std::filesystem::path& path, const SourceLocation& where) {
  image_format_for(path, where);
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw_input_error(where, "output path " + quoted(path) + " is a folder, not a file");
  const std::filesystem::path folder =
      path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  const std::filesystem::file_status folder_status = std::filesystem::status(folder, error);
  if (!std::filesystem::exists(folder_status))
    throw_input_error(where, "the folder " + quoted(folder) + " for output " + quoted(path) +
                                 " does not exist");
  if (!std::filesystem::is_directory(folder_status))
    throw_input_error(where, quoted(folder) + " (in output path " + quoted(path) +
                                 ") is not a folder");
  // Permission bits do not tell the whole story (root, ACLs, read-only mounts):
  // creating a file is the real test.
  const std::filesystem::path probe = temporary_path_for(path);
  const int descriptor = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (descriptor < 0)
    throw_input_error(where, "cannot create files in the folder " + quoted(folder) +
                                 " for output " + quoted(path) + ": " + std::strerror(errno));
  ::close(descriptor);
  ::unlink(probe.c_str());
}

void write_image(const std::filesystem::path& path, const ImageBuffer& image,
                 const WriteOptions& options) {
  const SourceLocation where{path.string(), 0, 0, {}};
  const ImageFormat format = image_format_for(path, where);
  AtomicOutputPath output(path);
  switch (format) {
    case ImageFormat::Png: write_png(output.temporary(), image, options, where); break;
    case ImageFormat::Exr: write_exr(output.temporary(), image, options, where); break;
    case ImageFormat::Tiff: write_tiff(output.temporary(), image, options, where); break;
  }
  output.commit();
}

}  // namespace limner
