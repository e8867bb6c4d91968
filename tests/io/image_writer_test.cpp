#include "io/image_writer.h"

#include "io/atomic_file.h"

#include "io/image_reader.h"
#include "support/image_files.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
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

using testing::FileImage;
using testing::read_exr_file;
using testing::read_png_file;
using testing::read_tiff_file;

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

  const FileImage image = read_png_file(path);
  ASSERT_TRUE(image.ok) << image.error;
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 1);
  ASSERT_EQ(image.channels, 4) << "AOV channels must be dropped from PNG";
  EXPECT_EQ(image.bits, 8);
  const int grey = expected_encoded(0.5, 255);
  ASSERT_EQ(grey, 188);  // the textbook value for linear 0.5
  const std::vector<std::uint16_t> expected = {
      188, 188, 188, 255,                                          // covered
      188, std::uint16_t(expected_encoded(0.2, 255)), 0, 128,      // 0.5 × 255 = 127.5 rounds up
      188, 0, 255, 0};                                             // background, transparent
  EXPECT_EQ(image.values, expected);
}

TEST_F(ImageWriterTest, PngAssociatedAlphaMultipliesEncodedColourAndIgnoresBackground) {
  const fs::path path = folder_ / "associated.png";
  WriteOptions options;
  options.background = kBackground;
  options.png_straight_alpha = false;
  write_image(path, three_pixel_image(), options);

  const FileImage image = read_png_file(path);
  ASSERT_EQ(image.values.size(), 12u) << image.error;
  const auto half_encoded = [](double linear) {
    return std::uint16_t(std::lround(0.5 * (1.055 * std::pow(linear, 1.0 / 2.4) - 0.055) * 255));
  };
  const std::vector<std::uint16_t> expected = {188, 188, 188, 255,                          //
                                               half_encoded(0.5), half_encoded(0.2), 0, 128,  //
                                               0, 0, 0, 0};
  EXPECT_EQ(image.values, expected);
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
  const FileImage read = read_png_file(path);
  const std::uint16_t quarter = std::uint16_t(expected_encoded(0.25, 255));
  const std::vector<std::uint16_t> expected = {255, 0, 0, 255, quarter, quarter, quarter, 255,
                                               0, 0, 0, 0};
  EXPECT_EQ(read.values, expected);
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

  const FileImage read = read_exr_file(path);
  ASSERT_TRUE(read.ok) << read.error;
  ASSERT_EQ(read.width, 3);
  ASSERT_EQ(read.height, 2);
  ASSERT_EQ(read.channels, 8);
  // EXR stores channels sorted by name; readers may reorder, so match by name.
  const std::set<std::string> read_names(read.names.begin(), read.names.end());
  EXPECT_EQ(read_names, std::set<std::string>(names.begin(), names.end()));
  EXPECT_EQ(read.attributes.count("non-float channel"), 0u) << read.attributes.at("non-float channel");
  for (const std::string& name : names) {
    const int written = image.channel_index(name);
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x)
        EXPECT_EQ(read.exr(x, y, name), image.at(x, y, written))
            << "channel " << name << " pixel (" << x << ", " << y << ")";
  }
  EXPECT_EQ(read.attributes.at("limner:scene"), "scenes/cup.json");
  EXPECT_EQ(read.attributes.at("limner:spp"), "16");
  EXPECT_EQ(read.attributes.at("Software"), "limner");
  EXPECT_EQ(read.attributes.at("compression"), "zip");
}

TEST_F(ImageWriterTest, ExrKeepsPremultipliedColourWithoutBackground) {
  const fs::path path = folder_ / "beauty.exr";
  WriteOptions options;
  options.background = kBackground;
  write_image(path, three_pixel_image(), options);
  const FileImage read = read_exr_file(path);
  ASSERT_EQ(read.channels, 5) << read.error;
  EXPECT_EQ(read.exr(1, 0, "R"), 0.25f);  // still premultiplied
  EXPECT_EQ(read.exr(1, 0, "A"), 0.5f);
  EXPECT_EQ(read.exr(2, 0, "R"), 0.0f);  // uncovered stays 0, not the background
  EXPECT_EQ(read.exr(2, 0, "Z"), 1e30f);
}

TEST_F(ImageWriterTest, TiffIsSixteenBitStraightAlphaSrgb) {
  const fs::path path = folder_ / "beauty.tif";
  WriteOptions options;
  options.background = kBackground;
  write_image(path, three_pixel_image(), options);

  const FileImage image = read_tiff_file(path);
  ASSERT_TRUE(image.ok) << image.error;
  ASSERT_EQ(image.channels, 4);
  EXPECT_EQ(image.bits, 16);
  EXPECT_EQ(image.tiff_extra_sample, EXTRASAMPLE_UNASSALPHA);
  EXPECT_EQ(image.tiff_compression, COMPRESSION_ADOBE_DEFLATE);
  const std::uint16_t grey = std::uint16_t(expected_encoded(0.5, 65535));
  const std::uint16_t green = std::uint16_t(expected_encoded(0.2, 65535));
  const std::vector<std::uint16_t> expected = {grey, grey, grey, 65535,  //
                                               grey, green, 0, 32768,    // 0.5 × 65535 = 32767.5
                                               grey, 0, 65535, 0};
  EXPECT_EQ(image.values, expected);
}

TEST_F(ImageWriterTest, SameImageGivesIdenticalBytesAtAnotherTime) {
  WriteOptions options;
  options.metadata["limner:scene"] = "builtin:demo";
  for (const char* name : {"a.png", "a.exr", "a.tif", "a.jpg"}) {
    write_image(folder_ / name, three_pixel_image(), options);
    write_text(folder_ / (std::string(name) + ".first"), file_contents(folder_ / name));
  }
  // Past a one-second boundary, so a time stamp in the file would change.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  for (const char* name : {"a.png", "a.exr", "a.tif", "a.jpg"}) {
    write_image(folder_ / name, three_pixel_image(), options);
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
  EXPECT_EQ(image_format_for("shot.jpg", {}), ImageFormat::Jpeg);
  EXPECT_EQ(image_format_for("shot.JPEG", {}), ImageFormat::Jpeg);
}

TEST_F(ImageWriterTest, UnsupportedExtensionIsBadInputNamingIt) {
  const SourceLocation where{"--output", 0, 0, {}};
  for (const char* name : {"shot.bmp", "shot", "shot.png.bak"}) {
    try {
      image_format_for(name, where);
      FAIL() << name << " was accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.kind(), ErrorKind::BadInput);
      EXPECT_EQ(error.where().file, "--output");
      EXPECT_NE(error.message().find(".png, .jpg, .jpeg, .exr, .tif, .tiff"), std::string::npos)
          << error.message();
    }
  }
  try {
    write_image(folder_ / "shot.bmp", three_pixel_image(), {});
    FAIL() << "write_image accepted .bmp";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find("\".bmp\""), std::string::npos) << error.message();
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
  EXPECT_NE(check_failure(folder_ / "frame.gif").find("unsupported"), std::string::npos);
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
  EXPECT_EQ(read_png_file(path).channels, 4);
  EXPECT_EQ(files_in_folder(), std::set<std::string>{"frame.png"});
}

TEST_F(ImageWriterTest, FailedWriteLeavesExistingFileUntouchedAndNoTemporary) {
  for (const char* name : {"frame.png", "frame.exr", "frame.tif", "frame.jpg"}) {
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
  EXPECT_EQ(files_in_folder(), (std::set<std::string>{"frame.png", "frame.exr", "frame.tif", "frame.jpg"}));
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

TEST_F(ImageWriterTest, WriteIntoMissingFolderIsRenderFailureWithTheSystemMessage) {
  try {
    write_image(folder_ / "missing" / "frame.png", three_pixel_image(), {});
    FAIL() << "wrote into a missing folder";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::RenderFailure);
    EXPECT_NE(error.message().find("cannot write png image: "), std::string::npos)
        << error.message();
    EXPECT_NE(error.message().find(std::strerror(ENOENT)), std::string::npos) << error.message();
  }
  EXPECT_TRUE(files_in_folder().empty());
}

// JPEG: no alpha, so the straight colour is composited over the background in
// linear light, then sRGB-encoded. Flat 16×16 areas (two 8×8 blocks each)
// come through the DCT within a couple of levels at quality 90.
TEST_F(ImageWriterTest, JpegCompositesOverTheBackgroundInLinearLight) {
  ImageBuffer image(32, 16, {"R", "G", "B", "A", "Z"});
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      // left half: straight (0.5, 0.2, 0) at coverage 0.5; right half: nothing seen
      const bool left = x < 16;
      const float values[5] = {left ? 0.25f : 0.0f, left ? 0.1f : 0.0f, 0.0f, left ? 0.5f : 0.0f, 1.0f};
      for (int c = 0; c < 5; ++c) image.at(x, y, c) = values[c];
    }
  const fs::path path = folder_ / "shot.jpeg";
  WriteOptions options;
  options.background = kBackground;  // (0.5, 0, 1)
  options.metadata["limner:spp"] = "16";
  write_image(path, image, options);

  const std::string bytes = file_contents(path);
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ((unsigned char)bytes[0], 0xFF);  // SOI
  EXPECT_EQ((unsigned char)bytes[1], 0xD8);
  EXPECT_EQ((unsigned char)bytes[bytes.size() - 2], 0xFF);  // EOI: the file is whole
  EXPECT_EQ((unsigned char)bytes[bytes.size() - 1], 0xD9);
  const DecodedImage read = read_image_file(path, {});
  ASSERT_EQ(read.width, 32);
  ASSERT_EQ(read.height, 16);
  ASSERT_EQ(read.channels, 3) << "JPEG has no alpha";
  EXPECT_TRUE(read.srgb_encoded);
  EXPECT_EQ(read.metadata.at("limner:spp"), "16");
  EXPECT_EQ(read.metadata.at("Software"), "limner");
  // 0.5·straight + 0.5·background, per channel.
  const int composite[3] = {expected_encoded(0.5 * 0.5 + 0.5 * 0.5, 255), expected_encoded(0.5 * 0.2, 255),
                            expected_encoded(0.5 * 1.0, 255)};
  const int background[3] = {expected_encoded(0.5, 255), 0, 255};
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(std::lround(read.at(4, 8, c) * 255.0f), composite[c], 3) << "channel " << c;
    EXPECT_NEAR(std::lround(read.at(27, 8, c) * 255.0f), background[c], 3) << "channel " << c;
  }
}

// An image that compresses badly (a hash per value), so its file is tens of kilobytes in every format.
ImageBuffer noise_image(int size) {
  ImageBuffer image(size, size, {"R", "G", "B", "A", "Z"});
  std::uint32_t state = 12345;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int c = 0; c < 5; ++c) {
        state = state * 1664525u + 1013904223u;
        image.at(x, y, c) = c == 3 ? 1.0f : float(state >> 8) / float(1 << 24);
      }
  return image;
}

// Runs `work` in a child process whose files may not grow beyond `limit`
// bytes (RLIMIT_FSIZE), with SIGXFSZ ignored so that write() fails with
// EFBIG, as it fails with ENOSPC on a full disk. Returns the child's exit code.
int in_child_with_file_size_limit(rlim_t limit, const std::function<int()>& work) {
  const pid_t child = ::fork();
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit bound{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &bound);
    ::_exit(work());
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

// Exit codes of the child: 0 it claimed success, 1 the expected RenderFailure, 2 any other outcome.
int write_expecting_failure(const fs::path& path, const ImageBuffer& image, const std::string& reason) {
  try {
    write_image(path, image, {});
    return 0;
  } catch (const Error& error) {
    const bool expected = error.kind() == ErrorKind::RenderFailure && error.where().file == path.string() &&
                          error.message().find("cannot write ") == 0 &&
                          error.message().find(reason) != std::string::npos;
    return expected ? 1 : 2;
  } catch (...) {
    return 2;
  }
}

TEST_F(ImageWriterTest, WriteThatHitsAFileSizeLimitFailsAndKeepsTheOldFile) {
  const ImageBuffer image = noise_image(96);
  for (const char* name : {"frame.png", "frame.jpg", "frame.exr", "frame.tif"}) {
    const fs::path path = folder_ / name;
    write_text(path, "the old, good frame");
    EXPECT_EQ(in_child_with_file_size_limit(8192, [&] { return write_expecting_failure(path, image, std::strerror(EFBIG)); }), 1)
        << name << ": the write must fail with the system's reason";
    EXPECT_EQ(file_contents(path), "the old, good frame") << name;
  }
  EXPECT_EQ(files_in_folder(), (std::set<std::string>{"frame.png", "frame.jpg", "frame.exr", "frame.tif"}))
      << "no temporary file may remain";
  // The same write without the limit succeeds: the limit was the only cause.
  write_image(folder_ / "frame.png", image, {});
  EXPECT_EQ(read_png_file(folder_ / "frame.png").width, 96);
}

// A real full file system: a 64 KiB tmpfs, which needs root (mount(2)); skipped where that is refused.
TEST_F(ImageWriterTest, WriteOnAFullDiskFailsAndKeepsTheOldFile) {
  const fs::path mount_point = folder_ / "small";
  fs::create_directory(mount_point);
  if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno)
                 << "); the file size limit test covers the same failure";
  const fs::path path = mount_point / "frame.png";
  write_image(path, three_pixel_image(), {});
  const std::string good = file_contents(path);
  const ImageBuffer big = noise_image(256);  // about 250 KB as PNG, 1.3 MB as EXR
  for (const char* name : {"frame.png", "frame.jpg", "frame.exr", "frame.tif"}) {
    const fs::path target = mount_point / name;
    if (target != path) write_text(target, "old");
    const std::string before = file_contents(target);
    EXPECT_EQ(write_expecting_failure(target, big, std::strerror(ENOSPC)), 1) << name;
    EXPECT_EQ(file_contents(target), before) << name;
  }
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(mount_point)) names.insert(entry.path().filename());
  EXPECT_EQ(names, (std::set<std::string>{"frame.png", "frame.jpg", "frame.exr", "frame.tif"}));
  EXPECT_EQ(read_png_file(path).width, 3) << "the old PNG is still whole";
  ::umount2(mount_point.c_str(), MNT_DETACH);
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
