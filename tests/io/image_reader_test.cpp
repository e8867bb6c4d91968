// Reading images: files made by libpng's simplified API and by limner's own
// writers (whose bytes tests/io/image_writer_test.cpp checks with independent
// decoders), values as stored, and every kind of bad file.
#include "io/image_reader.h"

#include "io/image_writer.h"
#include "support/image_files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;

class ImageReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / ("limner-reader-" + std::to_string(::getpid()) + "-" + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(folder_, ignored);
  }
  fs::path folder_;
};

// The BadInput message of reading `path`, or "" if it read.
std::string read_failure(const fs::path& path) {
  const SourceLocation where{"scene.json", 3, 7, "textures.paper"};
  try {
    read_image_file(path, where);
    return "";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_EQ(error.where().line, 3);
    EXPECT_NE(error.message().find(path.string()), std::string::npos) << error.message();
    return error.message();
  }
}

TEST_F(ImageReaderTest, PngValuesAsStoredForEveryChannelCount) {
  const std::vector<std::uint8_t> values = {0, 51, 128, 255, 7, 200, 99, 1};
  const char* const names[] = {"", "Y", "Y A", "R G B", "R G B A"};
  for (int channels = 1; channels <= 4; ++channels) {
    const fs::path path = folder_ / ("c" + std::to_string(channels) + ".png");
    const int width = 8 / channels;  // 8 values in one row (3 channels: 2 pixels, 6 values)
    const std::vector<std::uint8_t> row(values.begin(), values.begin() + width * channels);
    ASSERT_TRUE(testing::write_png_file(path, width, 1, channels, row));
    const DecodedImage image = read_image_file(path, {});
    ASSERT_EQ(image.width, width);
    ASSERT_EQ(image.height, 1);
    ASSERT_EQ(image.channels, channels);
    EXPECT_TRUE(image.srgb_encoded);
    std::string joined;
    for (const std::string& name : image.channel_names) joined += (joined.empty() ? "" : " ") + name;
    EXPECT_EQ(joined, names[channels]);
    for (size_t i = 0; i < row.size(); ++i) EXPECT_EQ(image.pixels[i], float(row[i]) / 255.0f) << i;
  }
}

TEST_F(ImageReaderTest, SixteenBitPngKeepsItsPrecision) {
  const fs::path path = folder_ / "deep.png";
  ASSERT_TRUE(testing::write_png16_file(path, 3, 2, {0, 1, 32768, 65535, 12345, 54321}));
  const DecodedImage image = read_image_file(path, {});
  ASSERT_EQ(image.channels, 1);
  EXPECT_EQ(image.at(1, 0, 0), 1.0f / 65535.0f);
  EXPECT_EQ(image.at(2, 0, 0), 32768.0f / 65535.0f);
  EXPECT_EQ(image.at(1, 1, 0), 12345.0f / 65535.0f);  // second row: top row first
}

TEST_F(ImageReaderTest, FormatComesFromTheBytesNotTheName) {
  const fs::path png = folder_ / "really_a_png.tif";
  ASSERT_TRUE(testing::write_png_file(png, 1, 1, 1, {77}));
  const DecodedImage image = read_image_file(png, {});
  EXPECT_EQ(image.pixels.at(0), 77.0f / 255.0f);
}

// Limner's own TIFF and EXR files read back to what was written (their bytes
// are checked against libtiff's and OpenEXR's plain readers in image_writer_test).
TEST_F(ImageReaderTest, ReadsTiffAndExrWithEveryChannel) {
  ImageBuffer buffer(2, 1, {"R", "G", "B", "A", "N.X", "Z"});
  const float values[2][6] = {{1.0f, 0.0f, 0.0f, 1.0f, -0.5f, 3.0f}, {0.0f, 0.0f, 0.0f, 0.0f, 0.25f, 1e20f}};
  for (int x = 0; x < 2; ++x)
    for (int c = 0; c < 6; ++c) buffer.at(x, 0, c) = values[x][c];
  write_image(folder_ / "a.exr", buffer, {});
  const DecodedImage exr = read_image_file(folder_ / "a.exr", {});
  EXPECT_FALSE(exr.srgb_encoded);
  ASSERT_EQ(exr.channels, 6);
  // Beauty first, then the file's (alphabetical) order.
  EXPECT_EQ(exr.channel_names, (std::vector<std::string>{"R", "G", "B", "A", "N.X", "Z"}));
  for (int x = 0; x < 2; ++x)
    for (int c = 0; c < 6; ++c) EXPECT_EQ(exr.at(x, 0, c), values[x][c]);

  write_image(folder_ / "a.tif", buffer, {});
  const DecodedImage tiff = read_image_file(folder_ / "a.tif", {});
  EXPECT_TRUE(tiff.srgb_encoded);
  ASSERT_EQ(tiff.channels, 4);
  EXPECT_EQ(tiff.at(0, 0, 0), 1.0f);
  EXPECT_EQ(tiff.at(0, 0, 1), 0.0f);
  EXPECT_EQ(tiff.at(1, 0, 3), 0.0f);
  EXPECT_EQ(tiff.metadata.at("Software"), "limner");
}

TEST_F(ImageReaderTest, PngTextBecomesMetadata) {
  WriteOptions options;
  options.metadata["limner:scene"] = "scenes/cup.json";
  options.metadata["limner:title"] = "Stillleben mit Äpfeln";  // not ASCII: an iTXt chunk
  write_image(folder_ / "a.png", ImageBuffer(1, 1, {"R", "G", "B", "A"}), options);
  const DecodedImage image = read_image_file(folder_ / "a.png", {});
  EXPECT_EQ(image.metadata.at("limner:scene"), "scenes/cup.json");
  EXPECT_EQ(image.metadata.at("limner:title"), "Stillleben mit Äpfeln");
  EXPECT_EQ(image.metadata.at("Software"), "limner");
}

TEST_F(ImageReaderTest, MissingFoldersFifosAndUnknownFilesAreBadInputNamingThem) {
  EXPECT_NE(read_failure(folder_ / "missing.png").find("does not exist"), std::string::npos);
  EXPECT_NE(read_failure(folder_).find("folder"), std::string::npos);
  const fs::path fifo = folder_ / "pipe.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(read_failure(fifo).find("not a regular file"), std::string::npos);  // and it does not block
  std::ofstream(folder_ / "empty.png").close();
  EXPECT_NE(read_failure(folder_ / "empty.png").find("empty"), std::string::npos);
  std::ofstream(folder_ / "text.png") << "this is not an image";
  EXPECT_NE(read_failure(folder_ / "text.png").find("not a PNG, JPEG, TIFF or OpenEXR"), std::string::npos);
}

// Every format cut short at several places: an error, never a crash or a
// silently padded image.
TEST_F(ImageReaderTest, TruncatedFilesAreBadInput) {
  ImageBuffer buffer(64, 48, {"R", "G", "B", "A"});
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 4; ++c) buffer.at(x, y, c) = c == 3 ? 1.0f : float((x * 7 + y * 13 + c * 5) % 17) / 16.0f;
  for (const char* name : {"a.png", "a.jpg", "a.tif", "a.exr"}) {
    write_image(folder_ / name, buffer, {});
    const std::string bytes = testing::file_bytes(folder_ / name);
    for (const double fraction : {0.1, 0.5, 0.9}) {
      const fs::path cut = folder_ / ("cut_" + std::to_string(int(fraction * 10)) + "_" + name);
      std::ofstream(cut, std::ios::binary) << bytes.substr(0, size_t(double(bytes.size()) * fraction));
      EXPECT_NE(read_failure(cut), "") << cut;
    }
    EXPECT_EQ(read_failure(folder_ / name), "") << name;  // the whole file reads
  }
}

TEST_F(ImageReaderTest, AHugeDeclaredSizeIsRefusedBeforeAllocating) {
  // A valid PNG whose header declares 100000 × 100000 pixels (40 GB as floats).
  const fs::path small = folder_ / "small.png";
  ASSERT_TRUE(testing::write_png_file(small, 1, 1, 1, {0}));
  std::string png = testing::file_bytes(small);
  // IHDR: length (bytes 8–11), type (12–15), width (16–19), height (20–23), …, CRC of type + data (29–32).
  const unsigned char hundred_thousand[4] = {0x00, 0x01, 0x86, 0xA0};
  for (int i = 0; i < 4; ++i) png[16 + i] = char(hundred_thousand[i]), png[20 + i] = char(hundred_thousand[i]);
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(png.data() + 12), 17);
  for (int i = 0; i < 4; ++i) png[29 + i] = char((crc >> (24 - 8 * i)) & 0xFF);
  std::ofstream(folder_ / "huge.png", std::ios::binary) << png;
  EXPECT_NE(read_failure(folder_ / "huge.png").find("larger than"), std::string::npos);
}

}  // namespace
}  // namespace limner
