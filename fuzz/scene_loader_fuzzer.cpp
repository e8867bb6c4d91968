// The JSON scene loader with --set overrides, as `limner render scene.json --set …`
// loads a scene: the input is the scene's text, then any number of lines
// "\n--set KEY=VALUE" (each one override). Files the scene names are read
// from examples/ (its assets) and nowhere else.
#include "fuzz_support.h"

#include "core/json_document.h"
#include "scene/scene_loader.h"

#include <vector>

namespace {

constexpr std::string_view kSetMarker = "\n--set ";

const std::filesystem::path& examples_folder() {
  static const std::filesystem::path folder = std::filesystem::path(LIMNER_SOURCE_DIR) / "examples";
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input = limner::fuzz::as_text(data, size);
  const size_t first_set = input.find(kSetMarker);
  const std::string text(input.substr(0, first_set));
  std::vector<std::string> overrides;
  for (size_t at = first_set; at != std::string_view::npos;) {
    const size_t begin = at + kSetMarker.size();
    at = input.find(kSetMarker, begin);
    overrides.emplace_back(input.substr(begin, at == std::string_view::npos ? std::string_view::npos : at - begin));
  }
  limner::fuzz::expect_only_input_errors([&] {
    auto document = limner::JsonDocument::parse_text(text, "fuzz.json", examples_folder());
    document->confine_files_to(examples_folder());
    // As a sequence does: the animation's range first, then its first and last frames.
    const limner::Animation animation = limner::read_scene_animation(*document, overrides);
    limner::load_scene_document(std::make_shared<limner::JsonDocument>(*document), overrides,
                                double(animation.first_frame));
    if (animation.last_frame != animation.first_frame)
      limner::load_scene_document(document, overrides, double(animation.last_frame));
  });
  return 0;
}
