#include "io/exr_format.h"

#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <cstring>

namespace limner {

namespace {

class MemoryOutput : public Imf::OStream {
 public:
  explicit MemoryOutput(std::vector<unsigned char>& bytes) : Imf::OStream("memory"), bytes_(bytes) {}
  void write(const char data[], int count) override {
    const size_t end = position_ + size_t(count);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + position_, data, size_t(count));
    position_ = end;
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override { position_ = size_t(position); }

 private:
  std::vector<unsigned char>& bytes_;
  size_t position_ = 0;
};

class MemoryInput : public Imf::IStream {
 public:
  explicit MemoryInput(std::span<const unsigned char> bytes) : Imf::IStream("memory"), bytes_(bytes) {}
  bool read(char out[], int count) override {
    if (count < 0 || size_t(count) > bytes_.size() - std::min(position_, bytes_.size()))
      throw Iex::InputExc("the file ends early (truncated)");
    std::memcpy(out, bytes_.data() + position_, size_t(count));
    position_ += size_t(count);
    return position_ < bytes_.size();
  }
  uint64_t tellg() override { return position_; }
  void seekg(uint64_t position) override { position_ = size_t(position); }

 private:
  std::span<const unsigned char> bytes_;
  size_t position_ = 0;
};

// Beauty channels first, as an application expects them; then the rest in the file's order.
int beauty_rank(const std::string& name) {
  static const char* const kOrder[] = {"R", "G", "B", "Y", "A"};
  for (int i = 0; i < 5; ++i)
    if (name == kOrder[i]) return i;
  return 5;
}

}  // namespace

bool has_exr_signature(std::span<const unsigned char> bytes) {
  return bytes.size() >= 4 && bytes[0] == 0x76 && bytes[1] == 0x2f && bytes[2] == 0x31 && bytes[3] == 0x01;
}

std::vector<unsigned char> encode_exr(const ImageBuffer& image,
                                      const std::map<std::string, std::string>& metadata,
                                      const SourceLocation& where) {
  std::vector<unsigned char> bytes;
  try {
    Imf::Header header(image.width(), image.height());
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const auto& [key, value] : metadata) {
      if (key == "DateTime") Imf::addCapDate(header, value);
      else header.insert(key, Imf::StringAttribute(value));
    }
    Imf::FrameBuffer frame;
    const size_t pixel_stride = sizeof(float) * size_t(image.channel_count());
    const size_t row_stride = pixel_stride * size_t(image.width());
    const char* base = reinterpret_cast<const char*>(image.data().data());
    for (int c = 0; c < image.channel_count(); ++c) {
      const std::string& name = image.channel_names()[size_t(c)];
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      frame.insert(name, Imf::Slice(Imf::FLOAT, const_cast<char*>(base + sizeof(float) * size_t(c)),
                                    pixel_stride, row_stride));
    }
    MemoryOutput stream(bytes);
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(frame);
    file.writePixels(image.height());
  } catch (const std::exception& error) {
    throw Error(ErrorKind::RenderFailure, where, std::string("cannot write openexr image: ") + error.what());
  }
  return bytes;
}

DecodedImage decode_exr(std::span<const unsigned char> bytes, const std::string& shown,
                        const SourceLocation& where) {
  DecodedImage image;
  try {
    MemoryInput stream(bytes);
    Imf::InputFile file(stream);
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    const std::int64_t width = std::int64_t(window.max.x) - window.min.x + 1;
    const std::int64_t height = std::int64_t(window.max.y) - window.min.y + 1;
    std::vector<std::string> names;
    for (auto channel = header.channels().begin(); channel != header.channels().end(); ++channel) {
      if (channel.channel().xSampling != 1 || channel.channel().ySampling != 1)
        throw_unreadable_image(where, shown, std::string("channel ") + channel.name() + " is subsampled");
      names.push_back(channel.name());
    }
    std::stable_sort(names.begin(), names.end(),
                     [](const std::string& a, const std::string& b) { return beauty_rank(a) < beauty_rank(b); });
    check_decoded_size(width, height, int(names.size()), shown, where);
    image.width = int(width), image.height = int(height), image.channels = int(names.size());
    image.channel_names = names;
    image.pixels.resize(size_t(width) * size_t(height) * names.size());
    Imf::FrameBuffer frame;
    const size_t pixel_stride = sizeof(float) * names.size();
    for (size_t c = 0; c < names.size(); ++c)
      frame.insert(names[c], Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + c, window, pixel_stride,
                                              pixel_stride * size_t(width)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    for (auto attribute = header.begin(); attribute != header.end(); ++attribute)
      if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&attribute.attribute()))
        image.metadata[attribute.name()] = text->value();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& error) {
    throw_unreadable_image(where, shown, error.what());
  }
  image.srgb_encoded = false;
  return image;
}

}  // namespace limner
