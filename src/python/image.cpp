#include "python/image.h"

#include "core/error.h"
#include "core/json_document.h"
#include "io/frame_path_pattern.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cctype>
#include <filesystem>

namespace py = pybind11;

namespace limner::python {

namespace {

// The beauty image's name, beside the AOVs'.
constexpr const char* kBeauty = "rgba";

// The buffer's channels of AOV `name`: itself (a scalar such as Z or
// layer0.thickness) or NAME.X/Y/Z(/W: motion), NAME.R/G/B, NAME.U/V (AovChannel::channel_names),
// or NAME00.R … NAME02.A (Cryptomatte).
std::vector<int> aov_channels(const ImageBuffer& buffer, const std::string& name) {
  if (name == kBeauty) return {buffer.channel_index("R"), buffer.channel_index("G"), buffer.channel_index("B"), buffer.channel_index("A")};
  std::vector<int> channels;
  const std::vector<std::string>& names = buffer.channel_names();
  for (int c = 0; c < int(names.size()); ++c) {
    const std::string& channel = names[c];
    const bool component = channel.size() == name.size() + 2 && channel.compare(0, name.size(), name) == 0 &&
                           channel[name.size()] == '.' && std::string("XYZWRGBUV").find(channel.back()) != std::string::npos;
    // Cryptomatte's ranked layers: CryptoObject00.R … CryptoObject02.A.
    const bool ranked = channel.size() == name.size() + 4 && channel.compare(0, name.size(), name) == 0 &&
                        std::isdigit(static_cast<unsigned char>(channel[name.size()])) &&
                        std::isdigit(static_cast<unsigned char>(channel[name.size() + 1])) &&
                        channel[name.size() + 2] == '.' && std::string("RGBA").find(channel.back()) != std::string::npos;
    if (channel == name || component || ranked) channels.push_back(c);
  }
  return channels;
}

py::array_t<float> channels_array(const ImageBuffer& buffer, const std::vector<int>& channels) {
  const int height = buffer.height(), width = buffer.width(), count = int(channels.size());
  py::array_t<float> array({height, width, count});
  float* out = array.mutable_data();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float* pixel = buffer.pixel(x, y);
      for (int c = 0; c < count; ++c) *out++ = pixel[channels[c]];
    }
  return array;
}

py::array_t<float> named_array(const Image& image, const std::string& name) {
  const bool known = name == kBeauty || std::find(image.aovs.begin(), image.aovs.end(), name) != image.aovs.end();
  if (!known) {
    std::vector<std::string> names{kBeauty};
    names.insert(names.end(), image.aovs.begin(), image.aovs.end());
    std::string message = "the image has no AOV '" + name + "'";
    const std::string suggestion = closest_match(name, names);
    if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
    message += " (it has:";
    for (const std::string& each : names) message += " " + each;
    throw py::key_error(message + "; ask for AOVs with render(aovs=[...]))");
  }
  return channels_array(image.buffer, aov_channels(image.buffer, name));
}

// Image.write: the CLI's output options (app/render_command.cpp), checked as it checks them.
void write(const Image& image, const py::object& path, const std::string& colorspace, bool exr_multipart,
           const std::string& ocio_config) {
  const std::string text = py::module_::import("os").attr("fspath")(path).cast<std::string>();
  const FramePathPattern pattern(text, SourceLocation{text});
  const std::filesystem::path file = pattern.path_for(image.frame);
  if (exr_multipart && image_format_for(file, SourceLocation{text}) != ImageFormat::Exr)
    throw_input_error(SourceLocation{"exr_multipart=True"}, "exr_multipart is for OpenEXR output: write NAME.exr");
  WriteOptions options = image.write_options;
  options.exr_multipart = exr_multipart;
  py::gil_scoped_release unlocked;  // an OpenColorIO config may be read
  if (!colorspace.empty())
    options.colorspace = OutputColorspace::find(colorspace, ocio_config, SourceLocation{"colorspace=" + colorspace});
  write_image(file, image.buffer, options);
}

py::bytes png_bytes(const Image& image) {
  const std::vector<unsigned char> bytes = encode_image(ImageFormat::Png, image.buffer, image.write_options);
  return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

}  // namespace

void bind_image(py::module_& module) {
  py::class_<Image>(module, "Image", R"(A rendered frame. image["rgba"] (also image.rgba, numpy.asarray(image)) is the
beauty image, linear and premultiplied by alpha as in the EXR; image["N"],
image["Z"]… are the AOVs asked for; each is a float32 array of shape
(height, width, channels).)")
      .def_property_readonly("width", [](const Image& image) { return image.buffer.width(); })
      .def_property_readonly("height", [](const Image& image) { return image.buffer.height(); })
      .def_readonly("frame", &Image::frame)
      .def_readonly("aovs", &Image::aovs, "The AOVs' names, in the order asked for.")
      .def_property_readonly("metadata", [](const Image& image) { return image.buffer.metadata(); },
                             "The image's own attributes, as the EXR gets them: the Cryptomatte manifests "
                             "(cryptomatte/KEY/name, hash, conversion, manifest).")
      .def_property_readonly("channels", [](const Image& image) { return image.buffer.channel_names(); },
                             "Every channel's name, as the EXR has them: R, G, B, A, N.X, N.Y, N.Z, Z, …")
      .def("keys", [](const Image& image) {
        std::vector<std::string> names{kBeauty};
        names.insert(names.end(), image.aovs.begin(), image.aovs.end());
        return names;
      })
      .def("__contains__", [](const Image& image, const std::string& name) {
        return name == kBeauty || std::find(image.aovs.begin(), image.aovs.end(), name) != image.aovs.end();
      })
      .def("__getitem__", &named_array, py::arg("name"))
      .def_property_readonly("rgba", [](const Image& image) { return named_array(image, kBeauty); })
      .def("__array__", [](const Image& image, const py::object& dtype) {
        py::array array = named_array(image, kBeauty);
        return dtype.is_none() ? array : array.attr("astype")(dtype).cast<py::array>();
      }, py::arg("dtype") = py::none())
      .def("write", &write, py::arg("path"), py::kw_only(), py::arg("colorspace") = "",
           py::arg("exr_multipart") = false, py::arg("ocio_config") = "",
           "Writes the image as `limner render -o PATH` does (the format by the extension: .png, .jpg, .exr with "
           "every AOV as a layer, .tif); a run of '#' or %04d in PATH is the frame number. COLORSPACE is "
           "--output-colorspace's: \"sRGB\", \"linear\", or a colour space or \"DISPLAY/VIEW\" of the OpenColorIO "
           "config OCIO_CONFIG (default: $OCIO); empty: sRGB for PNG, JPEG and TIFF, scene-linear for EXR. Only "
           "R, G, B are transformed, never alpha or an AOV. EXR_MULTIPART (.exr only) is --exr-multipart: one "
           "part per layer.")
      .def("png", &png_bytes, "The PNG file's bytes (8-bit sRGB, straight alpha), as write() would write them.")
      .def("_repr_png_", &png_bytes)
      .def("__repr__", [](const Image& image) {
        std::string text = "<limner.Image " + std::to_string(image.buffer.width()) + "x" +
                           std::to_string(image.buffer.height()) + " frame " + std::to_string(image.frame);
        for (const std::string& aov : image.aovs) text += " " + aov;
        return text + ">";
      });
}

}  // namespace limner::python
