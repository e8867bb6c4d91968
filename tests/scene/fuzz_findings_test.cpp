// Inputs that `make fuzz` found (fuzz/regressions/ holds the reproducers,
// which the sanitizer build's FuzzReplay tests replay): each must stay a
// located input error — exit 2 in the app — and nothing worse.
#include "scene/importer.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <iterator>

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

// An ASCII STL whose vertex line holds NUL bytes: Assimp throws (and, inside
// libassimp, leaks what it had read: fuzz/sanitizers/lsan.supp); limner
// reports it at the scene's location, naming the file.
TEST(FuzzFindings, BrokenAsciiStlIsALocatedInputError) {
  const fs::path file = mesh_reproducer("assimp-stl-leak", "broken.stl");
  SourceLocation where;
  where.file = "scene.json";
  where.line = 3;
  try {
    import_mesh_file(file, where);
    ADD_FAILURE() << "a broken STL was imported";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_EQ(error.where().file, "scene.json");
    EXPECT_EQ(error.where().line, 3);
    EXPECT_NE(error.message().find("broken.stl"), std::string::npos) << error.message();
  }
  fs::remove_all(file.parent_path());
}

}  // namespace
}  // namespace limner
