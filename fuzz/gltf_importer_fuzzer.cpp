// The glTF importer (tinygltf, then limner's accessors, nodes, cameras,
// lights and animation): the input is a .glb file when it starts with the
// binary container's magic "glTF", else a .gltf file. Buffers and images it
// names may be read only from its own scratch folder; data: URIs work.
#include "fuzz_support.h"

#include "core/file_confinement.h"
#include "scene/importer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes = limner::fuzz::as_text(data, size);
  const bool binary = bytes.substr(0, 4) == "glTF";
  const std::filesystem::path file = limner::fuzz::write_scratch_file(binary ? "input.glb" : "input.gltf", bytes);
  const limner::ScopedFileConfinement confinement(limner::canonical_path(limner::fuzz::scratch_folder()));
  limner::fuzz::expect_only_input_errors([&] {
    const limner::ImportedScene scene = limner::import_gltf(file, limner::fuzz::input_location("fuzz.gltf"));
    if (scene.animation) {
      // Posed at the start, in between and at the end, as a sequence samples it.
      const double end = scene.animation->duration();
      for (const double seconds : {0.0, end / 3.0, end}) limner::imported_scene_at(scene, seconds);
    }
  });
  return 0;
}
