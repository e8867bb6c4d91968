#include "io/jpeg_format.h"

#include <cstdio>  // jpeglib.h needs FILE and size_t declared first
#include <jerror.h>
#include <jpeglib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdlib>

namespace limner {

namespace {

// libjpeg's default error handler calls exit(); this one longjmps back to the
// setjmp in compress/decompress, which touch only objects owned by their
// callers, so no C++ destructor is skipped. Warnings are dropped (library code
// never prints) except a premature end of the data, which is an error here:
// libjpeg would otherwise pad a truncated file with grey.
struct JpegStatus {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  std::string message;
};

[[noreturn]] void on_jpeg_error(j_common_ptr info) {
  auto* status = reinterpret_cast<JpegStatus*>(info->err);
  char text[JMSG_LENGTH_MAX] = {};
  (*info->err->format_message)(info, text);
  status->message = text;
  std::longjmp(status->jump, 1);
}

void on_jpeg_message(j_common_ptr info, int level) {
  if (level < 0 && info->err->msg_code == JWRN_JPEG_EOF) on_jpeg_error(info);
}

void use_status(JpegStatus& status) {
  jpeg_std_error(&status.manager);
  status.manager.error_exit = on_jpeg_error;
  status.manager.emit_message = on_jpeg_message;
}

bool compress(jpeg_compress_struct& info, JpegStatus& status, int width, int height,
              std::span<const std::uint8_t> rgb, int quality,
              const std::vector<std::string>& comments, unsigned char*& buffer,
              unsigned long& size) {
  if (setjmp(status.jump)) return false;
  jpeg_create_compress(&info);
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = JDIMENSION(width);
  info.image_height = JDIMENSION(height);
  info.input_components = 3;
  info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, quality, TRUE);
  info.optimize_coding = TRUE;
  for (int c = 0; c < info.num_components; ++c)
    info.comp_info[c].h_samp_factor = info.comp_info[c].v_samp_factor = 1;
  jpeg_start_compress(&info, TRUE);
  for (const std::string& comment : comments)  // a marker holds at most 65533 bytes of data
    jpeg_write_marker(&info, JPEG_COM, reinterpret_cast<const JOCTET*>(comment.data()),
                      unsigned(std::min<size_t>(comment.size(), 65533)));
  while (info.next_scanline < info.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(rgb.data() + size_t(info.next_scanline) * size_t(width) * 3);
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  return true;
}

bool decompress(jpeg_decompress_struct& info, JpegStatus& status, std::span<const unsigned char> bytes,
                DecodedImage& image, std::vector<JSAMPLE>& row) {
  if (setjmp(status.jump)) return false;
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_save_markers(&info, JPEG_COM, 0xFFFF);
  jpeg_read_header(&info, TRUE);
  if (std::int64_t(info.image_width) * std::int64_t(info.image_height) > kMaxDecodedPixels) {
    status.message = "larger than the " + std::to_string(kMaxDecodedPixels) + " pixels limner reads";
    return false;
  }
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
    status.message = "CMYK JPEG is not supported (convert it to RGB)";
    return false;
  }
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  image.width = int(info.output_width), image.height = int(info.output_height);
  image.channels = info.output_components;
  const size_t row_values = size_t(image.width) * size_t(image.channels);
  row.resize(row_values);
  image.pixels.resize(row_values * size_t(image.height));
  while (info.output_scanline < info.output_height) {
    const size_t y = info.output_scanline;
    JSAMPROW rows[1] = {row.data()};
    jpeg_read_scanlines(&info, rows, 1);
    for (size_t i = 0; i < row_values; ++i) image.pixels[y * row_values + i] = float(row[i]) / 255.0f;
  }
  for (jpeg_saved_marker_ptr marker = info.marker_list; marker; marker = marker->next) {
    if (marker->marker != JPEG_COM) continue;
    const std::string text(reinterpret_cast<const char*>(marker->data), marker->data_length);
    const size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0) image.metadata["comment"] = text;
    else image.metadata[text.substr(0, equals)] = text.substr(equals + 1);
  }
  jpeg_finish_decompress(&info);
  return true;
}

}  // namespace

bool has_jpeg_signature(std::span<const unsigned char> bytes) {
  return bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
}

std::vector<unsigned char> encode_jpeg(int width, int height, std::span<const std::uint8_t> rgb,
                                       int quality, const std::map<std::string, std::string>& comments,
                                       const SourceLocation& where) {
  if (size_t(width) * size_t(height) * 3 != rgb.size() || width <= 0 || height <= 0 || width > 65500 ||
      height > 65500)
    throw Error(ErrorKind::RenderFailure, where,
                "cannot write jpeg image: " + std::to_string(width) + "x" + std::to_string(height) +
                    " is outside JPEG's 1…65500 pixels per side");
  JpegStatus status;
  use_status(status);
  jpeg_compress_struct info{};
  info.err = &status.manager;
  std::vector<std::string> comment_texts;
  for (const auto& [key, value] : comments) comment_texts.push_back(key + "=" + value);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  const bool ok = compress(info, status, width, height, rgb, quality, comment_texts, buffer, size);
  jpeg_destroy_compress(&info);
  std::vector<unsigned char> out;
  if (ok) out.assign(buffer, buffer + size);
  std::free(buffer);
  if (!ok) throw Error(ErrorKind::RenderFailure, where, "cannot write jpeg image: " + status.message);
  return out;
}

DecodedImage decode_jpeg(std::span<const unsigned char> bytes, const std::string& shown,
                         const SourceLocation& where) {
  JpegStatus status;
  use_status(status);
  jpeg_decompress_struct info{};
  info.err = &status.manager;
  DecodedImage image;
  std::vector<JSAMPLE> row;
  const bool ok = decompress(info, status, bytes, image, row);
  jpeg_destroy_decompress(&info);
  if (!ok) throw_unreadable_image(where, shown, status.message);
  image.srgb_encoded = true;
  image.channel_names = integer_channel_names(image.channels);
  return image;
}

}  // namespace limner
