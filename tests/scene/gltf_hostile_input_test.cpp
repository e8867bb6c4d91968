// glTF files built to break the importer (issue 17's bad-input campaign):
// counts whose byte sizes wrap around size_t, counts far beyond their
// buffers, and counts with no buffer at all. Each must be a located BadInput
// naming the file, found before anything of the claimed size is allocated.
#include "scene/importer.h"
#include "support/gltf_builder.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace limner {
namespace {

using nlohmann::json;
using testing::GltfBuilder;
using testing::kGltfFloat;

std::filesystem::path scratch_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto folder = std::filesystem::temp_directory_path() / ("limner_gltf_hostile_" + std::string(info->name()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// One node, one triangle primitive whose POSITION accessor the test then mangles.
struct OneTriangle {
  GltfBuilder gltf;
  int positions = -1;
  OneTriangle() {
    positions = gltf.add_vec3({1, 0, 0, 0, 1, 0, 0, 0, 1});
    gltf.set_scene({gltf.add_node({{"mesh", gltf.add_mesh("tri", {{"attributes", {{"POSITION", positions}}}})}})});
  }
  json& accessor() { return gltf.doc["accessors"][positions]; }
};

void expect_located_refusal(const std::filesystem::path& file, const std::string& fragment) {
  try {
    import_gltf(file, SourceLocation{"scene.json", 3, 9, "import"});
    ADD_FAILURE() << "no error for " << file;
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_EQ(error.where().file, "scene.json");
    EXPECT_EQ(error.where().line, 3);
    EXPECT_NE(error.message().find(file.string()), std::string::npos) << error.message();
    EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
  }
}

// 6148914691236517206 = (2^64 + 2) / 3: times 3 components it wraps to 2, and
// (count − 1)·12 + 12 wraps to 8, which fits the 36-byte view; the old bounds
// check passed and decoding wrote past a two-element vector.
TEST(GltfHostileInput, ACountWhoseByteSizeWrapsIsRefused) {
  const auto folder = scratch_folder();
  OneTriangle wrap;
  wrap.accessor()["count"] = std::uint64_t(6148914691236517206ULL);
  expect_located_refusal(wrap.gltf.write_gltf(folder / "wrap.gltf"), "more than any buffer holds");

  OneTriangle largest;
  largest.accessor()["count"] = std::numeric_limits<std::uint64_t>::max();
  expect_located_refusal(largest.gltf.write_gltf(folder / "largest.gltf"), "more than any buffer holds");
}

// 2^27, 2^31 and 2^40 elements in a 36-byte view: refused by the view's
// bounds, not after allocating gigabytes (3.2 GB and 48 s before) or with an
// unlocated std::bad_alloc.
TEST(GltfHostileInput, CountsBeyondTheirBufferAreRefusedBeforeAllocating) {
  const auto folder = scratch_folder();
  for (const int power : {27, 31, 40}) {
    OneTriangle huge;
    huge.accessor()["count"] = std::uint64_t(1) << power;
    expect_located_refusal(huge.gltf.write_gltf(folder / ("count" + std::to_string(power) + ".gltf")),
                           "runs past the end of buffer view");
  }
}

TEST(GltfHostileInput, AnAccessorWithoutABufferViewHasABoundedCount) {
  const auto folder = scratch_folder();
  OneTriangle zeros;
  zeros.accessor().erase("bufferView");
  zeros.accessor()["count"] = std::uint64_t(1) << 40;
  expect_located_refusal(zeros.gltf.write_gltf(folder / "zeros.gltf"), "without a buffer view");

  // Within the bound it is zeros: three coincident vertices, a degenerate mesh
  // (refused as such, which shows the count was read, not the buffer).
  OneTriangle small;
  small.accessor().erase("bufferView");
  expect_located_refusal(small.gltf.write_gltf(folder / "small.gltf"), "degenerate");
}

TEST(GltfHostileInput, ASparseCountAboveTheAccessorsCountIsRefused) {
  const auto folder = scratch_folder();
  OneTriangle sparse;
  const std::vector<std::uint8_t> which = {0, 1, 2, 0};
  const std::vector<float> values(12, 1.0f);
  const int index_view = sparse.gltf.add_view(which.data(), which.size());
  const int value_view = sparse.gltf.add_view(values.data(), values.size() * 4);
  sparse.accessor()["sparse"] = {{"count", 4},
                                 {"indices", {{"bufferView", index_view}, {"componentType", 5121}}},
                                 {"values", {{"bufferView", value_view}}}};
  expect_located_refusal(sparse.gltf.write_gltf(folder / "sparse.gltf"), "sparse count 4");
}

TEST(GltfHostileInput, AViewRunningPastItsBufferIsRefusedEvenWhenTheSumWraps) {
  const auto folder = scratch_folder();
  OneTriangle view;
  view.gltf.doc["bufferViews"][0]["byteOffset"] = std::numeric_limits<std::uint64_t>::max() - 3;
  expect_located_refusal(view.gltf.write_gltf(folder / "view.gltf"), "");
}

}  // namespace
}  // namespace limner
