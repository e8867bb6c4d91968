#include "io/image_writer.h"

#include "io/atomic_file.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace limner {
namespace {

namespace fs = std::filesystem;

// The sRGB encoding written out from IEC 61966-2-1 in double precision,
// independently of core/color.
int expected_encoded(double linear, double maximum) {
  const double encoded =
      linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
  return int(std::lround(encoded * maximum));
}

class ImageWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() /
              ("limner-io-" + std::to_string(::getpid()) + "-" + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(folder_, ignored);
  }

  std::set<std::string> files_in_folder() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_)) names.insert(entry.path().filename());
    return names;
  }

  fs::path folder_;
};

std::string file_contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct ReadImage {
  OIIO::ImageSpec spec;
  std::vector<float> floats;           // for EXR
  std::vector<std::uint16_t> integers; // 8- or 16-bit files, as stored
};

// Reads a file as stored: no premultiplication on read, native integer values.
ReadImage read_back(const fs::path& path, OIIO::TypeDesc type) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path.string(), &config);
  EXPECT_TRUE(input) << OIIO::geterror();
  ReadImage image;
  if (!input) return image;
  image.spec = input->spec();
  const size_t count = size_t(image.spec.width) * image.spec.height * image.spec.nchannels;
  if (type == OIIO::TypeDesc::FLOAT) {
    image.floats.resize(count);
    EXPECT_TRUE(input->read_image(0, 0, 0, -1, OIIO::TypeDesc::FLOAT, image.floats.data()))
        << input->geterror();
  } else if (type == OIIO::TypeDesc::UINT8) {
    std::vector<std::uint8_t> bytes(count);
    EXPECT_TRUE(input->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, bytes.data()))
        << input->geterror();
    image.integers.assign(bytes.begin(), bytes.end());
  } else {
    image.integers.resize(count);
    EXPECT_TRUE(input->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT16, image.integers.data()))
        << input->geterror();
  }
  return image;
}

// Three pixels: full coverage grey 0.5; half coverage with premultiplied
// (0.25, 0.1, 0) = straight (0.5, 0.2, 0); nothing seen. Plus a Z AOV.
ImageBuffer three_pixel_image() {
  ImageBuffer image(3, 1, {"R", "G", "B", "A", "Z"});
  const float values[3][5] = {{0.5f, 0.5f, 0.5f, 1.0f, 2.0f},
                              {0.25f, 0.1f, 0.0f, 0.5f, 3.0f},
                              {0.0f, 0.0f, 0.0f, 0.0f, 1e30f}};
  for (int x = 0; x < 3; ++x)
    for (int c = 0; c < 5; ++c) image.at(x, 0, c) = values[x][c];
  return image;
}

const Rgb kBackground(0.5f, 0.0f, 1.0f);

TEST_F(ImageWriterTest, PngIsStraightAlphaSrgbWithBackgroundWhereUncovered) {
  const fs::path path = folder_ / "beauty.png";
  WriteOptions options;
  options.background = kBackground;
  write_image(path, three_pixel_image(), options);

  const ReadImage image = read_back(path, OIIO::TypeDesc::UINT8);
  ASSERT_EQ(image.spec.width, 3);
  ASSERT_EQ(image.spec.height, 1);
  ASSERT_EQ(image.spec.nchannels, 4) << "AOV channels must be dropped from PNG";
  EXPECT_EQ(image.spec.format, OIIO::TypeDesc::UINT8);
  const int grey = expected_encoded(0.5, 255);
  ASSERT_EQ(grey, 188);  // the textbook value for linear 0.5
  const std::vector<std::uint16_t> expected = {
      188, 188, 188, 255,                                          // covered
      188, std::uint16_t(expected_encoded(0.2, 255)), 0, 128,      // 0.5 × 255 = 127.5 rounds up
      188, 0, 255, 0};                                             // background, transparent
  EXPECT_EQ(image.integers, expected);
}

TEST_F(ImageWriterTest, PngAssociatedAlphaMultipliesEncodedColourAndIgnoresBackground) {
  const fs::path path = folder_ / "associated.png";
  WriteOptions options;
  options.background = kBackground;
  options.png_straight_alpha = false;
  write_image(path, three_pixel_image(), options);

  const ReadImage image = read_back(path, OIIO::TypeDesc::UINT8);
  ASSERT_EQ(image.integers.size(), 12u);
  const auto half_encoded = [](double linear) {
    return std::uint16_t(std::lround(0.5 * (1.055 * std::pow(linear, 1.0 / 2.4) - 0.055) * 255));
  };
  const std::vector<std::uint16_t> expected = {188, 188, 188, 255,                          //
                                               half_encoded(0.5), half_encoded(0.2), 0, 128,  //
                                               0, 0, 0, 0};
  EXPECT_EQ(image.integers, expected);
}

TEST_F(ImageWriterTest, PngClampsOutOfRangeAndNaN) {
  ImageBuffer image(3, 1, {"R", "G", "B", "A"});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float values[3][4] = {{2.0f, -1.0f, nan, 1.0f},
                              {0.5f, 0.5f, 0.5f, 2.0f},   // A > 1: straight 0.25, alpha clamped
                              {0.1f, 0.1f, 0.1f, nan}};   // NaN coverage: treated as uncovered
  for (int x = 0; x < 3; ++x)
    for (int c = 0; c < 4; ++c) image.at(x, 0, c) = values[x][c];
  const fs::path path = folder_ / "clamped.png";
  write_image(path, image, {});
  const ReadImage read = read_back(path, OIIO::TypeDesc::UINT8);
  const std::uint16_t quarter = std::uint16_t(expected_encoded(0.25, 255));
  const std::vector<std::uint16_t> expected = {255, 0, 0, 255, quarter, quarter, quarter, 255,
                                               0, 0, 0, 0};
  EXPECT_EQ(read.integers, expected);
}

TEST_F(ImageWriterTest, ExrKeepsEveryChannelNameAndFloatValueExactly) {
  const std::vector<std::string> names = {"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "Z"};
  ImageBuffer image(3, 2, names);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 8; ++c)  // values a half-float would round: 1/3, 1e-7 offsets, large depths
        image.at(x, y, c) = float(c + 1) / 3.0f + float(x) * 1e-7f + float(y) * 12345.678f;
  const fs::path path = folder_ / "aovs.exr";
  WriteOptions options;
  options.metadata["limner:scene"] = "scenes/cup.json";
  options.metadata["limner:spp"] = "16";
  write_image(path, image, options);

  const ReadImage read = read_back(path, OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(read.spec.width, 3);
  ASSERT_EQ(read.spec.height, 2);
  ASSERT_EQ(read.spec.nchannels, 8);
  // EXR stores channels sorted by name; readers may reorder, so match by name.
  const std::set<std::string> read_names(read.spec.channelnames.begin(),
                                         read.spec.channelnames.end());
  EXPECT_EQ(read_names, std::set<std::string>(names.begin(), names.end()));
  for (int c = 0; c < 8; ++c) {
    const int written = image.channel_index(read.spec.channelnames[c]);
    ASSERT_GE(written, 0) << read.spec.channelnames[c];
    EXPECT_EQ(read.spec.channelformat(c), OIIO::TypeDesc::FLOAT) << read.spec.channelnames[c];
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x)
        EXPECT_EQ(read.floats[(size_t(y) * 3 + x) * 8 + c], image.at(x, y, written))
            << "channel " << read.spec.channelnames[c] << " pixel (" << x << ", " << y << ")";
  }
  ASSERT_GE(read.spec.alpha_channel, 0);
  EXPECT_EQ(read.spec.channelnames[read.spec.alpha_channel], "A");
  EXPECT_EQ(read.spec.get_string_attribute("limner:scene"), "scenes/cup.json");
  EXPECT_EQ(read.spec.get_string_attribute("limner:spp"), "16");
  EXPECT_EQ(read.spec.get_string_attribute("compression"), "zip");
}

TEST_F(ImageWriterTest, ExrKeepsPremultipliedColourWithoutBackground) {
  const fs::path path = folder_ / "beauty.exr";
  WriteOptions options;
  options.background = kBackground;
  write_image(path, three_pixel_image(), options);
  const ReadImage read = read_back(path, OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(read.spec.nchannels, 5);
  const int r = read.spec.channelindex("R"), a = read.spec.channelindex("A");
  ASSERT_GE(r, 0);
  ASSERT_GE(a, 0);
  EXPECT_EQ(read.floats[1 * 5 + r], 0.25f);  // still premultiplied
  EXPECT_EQ(read.floats[1 * 5 + a], 0.5f);
  EXPECT_EQ(read.floats[2 * 5 + r], 0.0f);  // uncovered stays 0, not the background
}

TEST_F(ImageWriterTest, TiffIsSixteenBitStraightAlphaSrgb) {
  const fs::path path = folder_ / "beauty.tif";
  WriteOptions options;
  options.background = kBackground;
  write_image(path, three_pixel_image(), options);

  const ReadImage image = read_back(path, OIIO::TypeDesc::UINT16);
  ASSERT_EQ(image.spec.nchannels, 4);
  EXPECT_EQ(image.spec.format, OIIO::TypeDesc::UINT16);
  const std::uint16_t grey = std::uint16_t(expected_encoded(0.5, 65535));
  const std::uint16_t green = std::uint16_t(expected_encoded(0.2, 65535));
  const std::vector<std::uint16_t> expected = {grey, grey, grey, 65535,  //
                                               grey, green, 0, 32768,    // 0.5 × 65535 = 32767.5
                                               grey, 0, 65535, 0};
  EXPECT_EQ(image.integers, expected);
}

TEST_F(ImageWriterTest, SameImageGivesIdenticalBytesAtAnotherTime) {
  for (const char* name : {"a.png", "a.exr", "a.tif"}) {
    write_image(folder_ / name, three_pixel_image(), {});
    write_text(folder_ / (std::string(name) + ".first"), file_contents(folder_ / name));
  }
  // Past a one-second boundary, so a time stamp in the file would change.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  for (const char* name : {"a.png", "a.exr", "a.tif"}) {
    write_image(folder_ / name, three_pixel_image(), {});
    EXPECT_EQ(file_contents(folder_ / name), file_contents(folder_ / (std::string(name) + ".first")))
        << name;
  }
}

TEST_F(ImageWriterTest, FormatComesFromTheExtensionIgnoringCase) {
  EXPECT_EQ(image_format_for("a/shot.0001.png", {}), ImageFormat::Png);
  EXPECT_EQ(image_format_for("shot.PNG", {}), ImageFormat::Png);
  EXPECT_EQ(image_format_for("shot.Exr", {}), ImageFormat::Exr);
  EXPECT_EQ(image_format_for("shot.tif", {}), ImageFormat::Tiff);
  EXPECT_EQ(image_format_for("shot.TIFF", {}), ImageFormat::Tiff);
}

TEST_F(ImageWriterTest, UnsupportedExtensionIsBadInputNamingIt) {
  const SourceLocation where{"--output", 0, 0, {}};
  for (const char* name : {"shot.jpg", "shot", "shot.png.bak"}) {
    try {
      image_format_for(name, where);
      FAIL() << name << " was accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.kind(), ErrorKind::BadInput);
      EXPECT_EQ(error.where().file, "--output");
      EXPECT_NE(error.message().find(".png, .exr, .tif, .tiff"), std::string::npos)
          << error.message();
    }
  }
  try {
    write_image(folder_ / "shot.jpg", three_pixel_image(), {});
    FAIL() << "write_image accepted .jpg";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find("\".jpg\""), std::string::npos) << error.message();
  }
  EXPECT_TRUE(files_in_folder().empty());
}

// Runs check_output_path and returns the BadInput message, or "" when it passed.
std::string check_failure(const fs::path& path) {
  try {
    check_output_path(path, SourceLocation{"--output", 0, 0, {}});
    return "";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    return error.message();
  }
}

TEST_F(ImageWriterTest, CheckOutputPathAcceptsAWritableFolderAndLeavesNothing) {
  EXPECT_EQ(check_failure(folder_ / "frame.exr"), "");
  write_text(folder_ / "existing.png", "old");
  EXPECT_EQ(check_failure(folder_ / "existing.png"), "");  // will be replaced
  EXPECT_EQ(files_in_folder(), std::set<std::string>{"existing.png"});
  EXPECT_EQ(file_contents(folder_ / "existing.png"), "old");
}

TEST_F(ImageWriterTest, CheckOutputPathRejectsBadPaths) {
  EXPECT_NE(check_failure(folder_ / "frame.jpg").find("unsupported"), std::string::npos);
  EXPECT_NE(check_failure(folder_ / "missing" / "frame.png").find("does not exist"),
            std::string::npos);
  write_text(folder_ / "file", "x");
  EXPECT_NE(check_failure(folder_ / "file" / "frame.png").find("not a folder"), std::string::npos);
  fs::create_directory(folder_ / "looks_like.png");
  EXPECT_NE(check_failure(folder_ / "looks_like.png").find("is a folder"), std::string::npos);
}

TEST_F(ImageWriterTest, CheckOutputPathRejectsAReadOnlyFolder) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "running as root, which may write into read-only folders; the unwritable "
                    "case is covered by a parent that is a regular file";
  const fs::path locked = folder_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string message = check_failure(locked / "frame.png");
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_NE(message.find("cannot create files"), std::string::npos) << message;
}

TEST_F(ImageWriterTest, WriteReplacesAnExistingFile) {
  const fs::path path = folder_ / "frame.png";
  write_text(path, "old");
  write_image(path, three_pixel_image(), {});
  EXPECT_EQ(read_back(path, OIIO::TypeDesc::UINT8).spec.nchannels, 4);
  EXPECT_EQ(files_in_folder(), std::set<std::string>{"frame.png"});
}

TEST_F(ImageWriterTest, FailedWriteLeavesExistingFileUntouchedAndNoTemporary) {
  for (const char* name : {"frame.png", "frame.exr", "frame.tif"}) {
    const fs::path path = folder_ / name;
    write_text(path, "old");
    try {
      write_image(path, ImageBuffer(), {});  // 0×0: nothing to write
      FAIL() << name << ": an empty image was written";
    } catch (const Error& error) {
      EXPECT_EQ(error.kind(), ErrorKind::RenderFailure);
      EXPECT_EQ(error.where().file, path.string());
    }
    EXPECT_EQ(file_contents(path), "old") << name;
  }
  EXPECT_EQ(files_in_folder(), (std::set<std::string>{"frame.png", "frame.exr", "frame.tif"}));
}

TEST_F(ImageWriterTest, FailedRenameRemovesTheWrittenTemporary) {
  // The image itself writes fine; moving it over a non-empty folder cannot succeed.
  const fs::path path = folder_ / "taken.exr";
  fs::create_directory(path);
  write_text(path / "keep", "inside");
  try {
    write_image(path, three_pixel_image(), {});
    FAIL() << "replaced a folder";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::RenderFailure);
  }
  EXPECT_EQ(files_in_folder(), std::set<std::string>{"taken.exr"});
  EXPECT_EQ(file_contents(path / "keep"), "inside");
}

TEST_F(ImageWriterTest, WriteIntoMissingFolderIsRenderFailureWithOpenImageIOMessage) {
  try {
    write_image(folder_ / "missing" / "frame.png", three_pixel_image(), {});
    FAIL() << "wrote into a missing folder";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::RenderFailure);
    EXPECT_NE(error.message().find("cannot write png image: "), std::string::npos)
        << error.message();
    EXPECT_GT(error.message().size(), std::string("cannot write png image: ").size());
  }
  EXPECT_TRUE(files_in_folder().empty());
}

TEST_F(ImageWriterTest, AtomicOutputPathRemovesAnUncommittedTemporary) {
  const fs::path destination = folder_ / "scene.json";
  write_text(destination, "old");
  fs::path temporary;
  {
    AtomicOutputPath output(destination);
    temporary = output.temporary();
    EXPECT_EQ(temporary.parent_path(), folder_);
    EXPECT_EQ(temporary.extension(), ".json");
    EXPECT_EQ(temporary.filename().string().front(), '.');
    write_text(temporary, "half written");
    // leaving the scope without commit(), as an exception would
  }
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(file_contents(destination), "old");
}

TEST_F(ImageWriterTest, AtomicOutputPathCommitReplacesTheDestination) {
  const fs::path destination = folder_ / "scene.json";
  write_text(destination, "old");
  AtomicOutputPath output(destination);
  EXPECT_NE(output.temporary(), AtomicOutputPath(destination).temporary());  // unique names
  write_text(output.temporary(), "new");
  output.commit();
  EXPECT_TRUE(output.committed());
  EXPECT_EQ(file_contents(destination), "new");
  EXPECT_EQ(files_in_folder(), std::set<std::string>{"scene.json"});
}

}  // namespace
}  // namespace limner
