#include "io/image_reader.h"

#include "io/exr_format.h"
#include "io/jpeg_format.h"
#include "io/png_format.h"
#include "io/tiff_format.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace limner {

int DecodedImage::channel_index(const std::string& name) const {
  for (size_t i = 0; i < channel_names.size(); ++i)
    if (channel_names[i] == name) return int(i);
  return -1;
}

void throw_unreadable_image(const SourceLocation& where, const std::string& shown, const std::string& reason) {
  throw_input_error(where, "cannot read " + shown + (reason.empty() ? "" : ": " + reason));
}

void check_decoded_size(std::int64_t width, std::int64_t height, int channels, const std::string& shown,
                        const SourceLocation& where) {
  if (width <= 0 || height <= 0 || channels <= 0)
    throw_unreadable_image(where, shown, "it has no pixels");
  if (width > kMaxDecodedPixels || height > kMaxDecodedPixels || width * height > kMaxDecodedPixels)
    throw_unreadable_image(where, shown,
                           std::to_string(width) + "x" + std::to_string(height) + " is larger than the " +
                               std::to_string(kMaxDecodedPixels) + " pixels limner reads");
}

std::vector<std::string> integer_channel_names(int channels) {
  static const std::vector<std::vector<std::string>> kNames = {
      {}, {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  if (channels >= 0 && channels <= 4) return kNames[size_t(channels)];
  std::vector<std::string> names = kNames[4];
  for (int c = 4; c < channels; ++c) names.push_back("C" + std::to_string(c));
  return names;
}

DecodedImage decode_image(std::span<const unsigned char> bytes, const std::string& shown,
                          const SourceLocation& where) {
  if (has_png_signature(bytes)) return decode_png(bytes, shown, where);
  if (has_jpeg_signature(bytes)) return decode_jpeg(bytes, shown, where);
  if (has_tiff_signature(bytes)) return decode_tiff(bytes, shown, where);
  if (has_exr_signature(bytes)) return decode_exr(bytes, shown, where);
  throw_unreadable_image(where, shown,
                         bytes.empty() ? "the file is empty"
                                       : "not a PNG, JPEG, TIFF or OpenEXR file (by its first bytes)");
}

DecodedImage read_image_file(const std::filesystem::path& path, const SourceLocation& where,
                             const std::string& what) {
  const std::string shown = what + " '" + path.string() + "'";
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (descriptor < 0) {
    const int error = errno;
    throw_unreadable_image(where, shown, error == ENOENT ? "it does not exist" : std::strerror(error));
  }
  struct stat status {};
  std::vector<unsigned char> bytes;
  std::string problem;
  if (::fstat(descriptor, &status) != 0) {
    problem = std::strerror(errno);
  } else if (S_ISDIR(status.st_mode)) {
    problem = "it is a folder, not an image";
  } else if (!S_ISREG(status.st_mode)) {
    problem = "it is not a regular file";
  } else {
    bytes.resize(size_t(status.st_size));
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t count = ::read(descriptor, bytes.data() + done, bytes.size() - done);
      if (count < 0 && errno == EINTR) continue;
      if (count < 0) {
        problem = std::strerror(errno);
        break;
      }
      if (count == 0) break;  // shrank while reading: decode what is there
      done += size_t(count);
    }
    bytes.resize(done);
  }
  ::close(descriptor);
  if (!problem.empty()) throw_unreadable_image(where, shown, problem);
  return decode_image(bytes, shown, where);
}

}  // namespace limner
