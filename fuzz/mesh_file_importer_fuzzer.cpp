// The mesh-file importer (Assimp, then limner's triangle meshes and node
// transforms) on OBJ, PLY and STL bytes: the input's first byte picks the
// format ('o' OBJ, 'p' PLY, 's' STL; other bytes by their value modulo 3),
// the rest is the file. Material libraries and other files it names may be
// read only from its own scratch folder.
#include "fuzz_support.h"

#include "core/file_confinement.h"
#include "scene/importer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".stl"};
  const char kind = char(data[0]);
  const char* extension = kind == 'o' ? ".obj" : kind == 'p' ? ".ply" : kind == 's' ? ".stl" : kExtensions[data[0] % 3];
  const std::filesystem::path file =
      limner::fuzz::write_scratch_file(std::string("input") + extension, limner::fuzz::as_text(data + 1, size - 1));
  const limner::ScopedFileConfinement confinement(limner::canonical_path(limner::fuzz::scratch_folder()));
  limner::fuzz::expect_only_input_errors(
      [&] { limner::import_mesh_file(file, limner::fuzz::input_location(std::string("fuzz") + extension)); });
  return 0;
}
