// Inputs that `make fuzz` found (fuzz/regressions/ holds the reproducers,
// which the sanitizer build's FuzzReplay tests replay): each must stay a
// located input error — exit 2 in the app — and nothing worse.
#include "scene/importer.h"
#include "scene/scene_loader.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace limner {
namespace {

namespace fs = std::filesystem;

// A reproducer of fuzz/regressions/<target>/ without its first byte, which
// only picks the format for the mesh-file fuzzer, written as `name`.
fs::path mesh_reproducer(const std::string& reproducer, const std::string& name) {
  std::ifstream in(testing::source_dir() / "fuzz/regressions/mesh_file_importer" / reproducer, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_GT(bytes.size(), 1u) << reproducer;
  const fs::path folder = fs::temp_directory_path() / ("limner-fuzz-findings-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::ofstream(folder / name, std::ios::binary) << bytes.substr(1);
  return folder / name;
}

// Importing `file` is a BadInput error at scene.json:`line` whose message
// holds each of `fragments`.
void expect_located_input_error(const fs::path& file, int line, const std::vector<std::string>& fragments) {
  SourceLocation where;
  where.file = "scene.json";
  where.line = line;
  try {
    import_mesh_file(file, where);
    ADD_FAILURE() << file << " was imported";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_EQ(error.where().file, "scene.json");
    EXPECT_EQ(error.where().line, line);
    for (const std::string& fragment : fragments)
      EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
  }
  fs::remove_all(file.parent_path());
}

// An ASCII STL whose vertex line holds NUL bytes: Assimp throws (and, inside
// libassimp, leaks what it had read: fuzz/sanitizers/lsan.supp); limner
// reports it at the scene's location, naming the file.
TEST(FuzzFindings, BrokenAsciiStlIsALocatedInputError) {
  expect_located_input_error(mesh_reproducer("assimp-stl-leak", "broken.stl"), 3, {"broken.stl"});
}

// A binary PLY whose first face has no vertices (its data shifted by a
// mutation): Assimp 5.2's triangulation asserts and aborts on such a face, so
// limner walks the faces first and reports the face.
TEST(FuzzFindings, PlyFaceWithoutVerticesIsALocatedInputError) {
  expect_located_input_error(mesh_reproducer("assimp-ply-empty-face", "shifted.ply"), 4,
                             {"shifted.ply", "face 0 has no vertices"});
}

// A PLY header with a NUL byte before `element face 2`: limner's reader took
// the line for an unknown keyword and saw no faces, Assimp read a face
// element and aborted on it. A header line limner cannot read the same way
// is now an error of its own.
TEST(FuzzFindings, PlyHeaderLineWithANulIsALocatedInputError) {
  expect_located_input_error(mesh_reproducer("assimp-ply-header-nul", "nul-header.ply"), 5,
                             {"nul-header.ply", "header is malformed"});
}

// An animation track whose path holds '=' ("objec=ts.0.transform.rotate"):
// the override it made wrote key "objec", and marking where it wrote walked the
// path again, into a key that was not there (nlohmann asserts). The path is
// refused where it is read, and the override returns where it wrote.
TEST(FuzzFindings, TrackPathWithAnEqualsSignIsALocatedInputError) {
  std::ifstream in(testing::source_dir() / "fuzz/regressions/scene_loader/track-path-with-equals.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  try {
    load_scene_document(JsonDocument::parse_text(text, "track.json"), {}, 1.0);
    ADD_FAILURE() << "the scene loaded";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_EQ(error.where().file, "track.json");
    EXPECT_EQ(error.where().line, 18);
    EXPECT_NE(error.message().find("without '='"), std::string::npos) << error.message();
  }
}

}  // namespace
}  // namespace limner
