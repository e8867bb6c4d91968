#include "app/render_arguments.h"

#include "app/whole_number_option.h"
#include "render/renderer.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <sstream>

namespace limner::app {

void add_image_options(CLI::App& command, RenderArguments& arguments) {
  add_scene_arguments(command, arguments.scene);
  command.add_option("--size", arguments.size, "Image size, e.g. 1920x1080 (sets render.width and render.height).")
      ->type_name("WxH");
  command.add_option("--spp", arguments.spp,
                     "Samples per pixel at most (sets render.spp); adaptive antialiasing stops smooth pixels at spp/16.")
      ->type_name("N")
      ->check(whole_number(1, std::numeric_limits<int>::max()));
  command.add_option("--seed", arguments.seed, "Sample seed (sets render.seed).")
      ->type_name("N")
      ->check(whole_number(std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max()));
  command.add_option("--threads", arguments.threads,
                     "Worker threads; 0 = all cores, at most " + std::to_string(kMaxRenderThreads) +
                         ". The image is identical for any value.")
      ->type_name("N")
      ->check(whole_number(0, kMaxRenderThreads));
  command.add_option("--look", arguments.look, "Render every object with this look (phong, ...), ignoring its style's look.")
      ->type_name("NAME");
  command.add_option("--aov", arguments.aovs,
                     "Comma-separated AOVs to add as EXR layers: N (normal), P (position), Z (camera distance), uv,\n"
                     "objectid, CryptoObject and CryptoMaterial (Cryptomatte ID mattes with their manifest),\n"
                     "and each look's own (see docs).")
      ->type_name("LIST");
  command.add_flag("--exr-multipart", arguments.exr_multipart,
                   "EXR output: one part per layer (rgba, N, Z, CryptoObject00, ...) instead of one part\n"
                   "holding every channel, for readers that load one part per pass.");
  command.add_option("--output-colorspace", arguments.output_colorspace,
                     "Colour space of the written colour (never of alpha or AOVs). Default: sRGB for PNG, JPEG\n"
                     "and TIFF, scene-linear for EXR. Without a config: sRGB or linear. With an OpenColorIO\n"
                     "config in $OCIO: any of its colour spaces, or DISPLAY/VIEW (e.g. \"sRGB/Filmic\").")
      ->type_name("NAME");
}

std::vector<std::string> option_overrides(const RenderArguments& arguments) {
  std::vector<std::string> extra;
  if (!arguments.size.empty()) {
    // from_chars, not sscanf's %d, whose overflow is undefined.
    const std::string& text = arguments.size;
    int width = 0, height = 0;
    const auto [width_end, width_error] = std::from_chars(text.data(), text.data() + text.size(), width);
    const bool by = width_error == std::errc() && width_end < text.data() + text.size() && *width_end == 'x';
    const auto [height_end, height_error] =
        by ? std::from_chars(width_end + 1, text.data() + text.size(), height) : std::from_chars_result{width_end, std::errc::invalid_argument};
    if (!by || height_error != std::errc() || height_end != text.data() + text.size())
      throw_input_error(SourceLocation{"--size " + arguments.size}, "--size must be WIDTHxHEIGHT, e.g. 1920x1080");
    extra.push_back("render.width=" + std::to_string(width));
    extra.push_back("render.height=" + std::to_string(height));
  }
  if (arguments.spp) extra.push_back("render.spp=" + std::to_string(*arguments.spp));
  if (arguments.seed) extra.push_back("render.seed=" + std::to_string(*arguments.seed));
  if (arguments.threads < 0) throw_input_error(SourceLocation{"--threads"}, "--threads must be 0 (all cores) or more");
  return extra;
}

std::vector<std::string> forwarded_image_options(const RenderArguments& arguments) {
  std::vector<std::string> words;
  if (!arguments.scene.camera.empty()) words.insert(words.end(), {"--camera", arguments.scene.camera});
  if (!arguments.scene.animation.empty()) words.insert(words.end(), {"--animation", arguments.scene.animation});
  for (const std::string& assignment : arguments.scene.sets) words.insert(words.end(), {"--set", assignment});
  if (!arguments.size.empty()) words.insert(words.end(), {"--size", arguments.size});
  if (arguments.spp) words.insert(words.end(), {"--spp", std::to_string(*arguments.spp)});
  if (arguments.seed) words.insert(words.end(), {"--seed", std::to_string(*arguments.seed)});
  if (arguments.threads > 0) words.insert(words.end(), {"--threads", std::to_string(arguments.threads)});
  if (!arguments.look.empty()) words.insert(words.end(), {"--look", arguments.look});
  if (!arguments.aovs.empty()) words.insert(words.end(), {"--aov", arguments.aovs});
  if (arguments.exr_multipart) words.push_back("--exr-multipart");
  if (!arguments.output_colorspace.empty()) words.insert(words.end(), {"--output-colorspace", arguments.output_colorspace});
  return words;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace limner::app
