#include "app/commands.h"
#include "app/scene_arguments.h"

#include "io/image_writer.h"
#include "io/progress.h"
#include "render/renderer.h"

#include <tbb/global_control.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace limner::app {

namespace {

struct RenderArguments {
  SceneArguments scene;
  std::string output;
  std::string size;
  std::optional<int> spp;
  std::optional<long long> seed;
  int threads = 0;
  std::string look;
  std::string aovs;
  bool quiet = false;
  std::string progress = "auto";
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

std::string default_output(const SceneArguments& scene) {
  if (scene.scene.empty()) return "demo.png";
  return std::filesystem::path(scene.scene).stem().string() + ".png";
}

int run_render(const RenderArguments& arguments) {
  std::vector<std::string> extra;
  if (!arguments.size.empty()) {
    int width = 0, height = 0;
    char trailing = 0;
    if (std::sscanf(arguments.size.c_str(), "%dx%d%c", &width, &height, &trailing) != 2)
      throw_input_error(SourceLocation{"--size " + arguments.size}, "--size must be WIDTHxHEIGHT, e.g. 1920x1080");
    extra.push_back("render.width=" + std::to_string(width));
    extra.push_back("render.height=" + std::to_string(height));
  }
  if (arguments.spp) extra.push_back("render.spp=" + std::to_string(*arguments.spp));
  if (arguments.seed) extra.push_back("render.seed=" + std::to_string(*arguments.seed));
  if (arguments.threads < 0) throw_input_error(SourceLocation{"--threads"}, "--threads must be 0 (all cores) or more");

  const ProgressMode requested = parse_progress_mode(arguments.progress, SourceLocation{"--progress " + arguments.progress});
  const std::filesystem::path output = arguments.output.empty() ? default_output(arguments.scene) : arguments.output;
  const SourceLocation output_where{"-o " + output.string()};
  const ImageFormat format = image_format_for(output, output_where);
  const std::vector<std::string> aovs = split_list(arguments.aovs);
  if (!aovs.empty() && format != ImageFormat::Exr)
    throw_input_error(SourceLocation{"--aov " + arguments.aovs}, "AOVs are written as layers of an OpenEXR file: use -o NAME.exr");

  std::unique_ptr<tbb::global_control> thread_limit;
  if (arguments.threads > 0)
    thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, arguments.threads);

  const SceneDesc scene = load_scene(arguments.scene, extra);
  check_output_path(output, output_where);
  RenderSceneOptions scene_options;
  scene_options.look_override = arguments.look;
  if (!arguments.look.empty()) {
    const auto names = look_names();
    if (std::find(names.begin(), names.end(), arguments.look) == names.end()) {
      std::string message = "unknown look '" + arguments.look + "' (looks:";
      for (const std::string& name : names) message += " " + name;
      throw_input_error(SourceLocation{"--look " + arguments.look}, message + ")");
    }
  }
  const RenderScene render_scene(scene, scene_options);
  check_aov_names(render_scene, aovs, SourceLocation{"--aov " + arguments.aovs});

  const RenderSettings& settings = scene.render;
  ProgressReporter progress(arguments.quiet ? ProgressMode::None : requested,
                            int64_t(settings.width) * settings.height, "rendering " + output.filename().string());
  RenderOptions options;
  options.threads = arguments.threads;
  options.aovs = aovs;
  options.on_progress = [&progress](int64_t pixels) { progress.advance(pixels); };
  RenderStats stats;
  const ImageBuffer image = render_image(render_scene, options, &stats);
  progress.finish();

  WriteOptions write_options;
  write_options.background = settings.background;
  write_options.metadata["limner:scene"] = scene.source;
  write_options.metadata["limner:spp"] = std::to_string(settings.spp);
  write_options.metadata["limner:seed"] = std::to_string(settings.seed);
  write_image(output, image, write_options);

  if (!arguments.quiet) {
    const double rays = double(stats.camera_rays + stats.shadow_rays);
    std::ostringstream summary;
    summary.precision(3);
    summary << "limner: wrote " << output.string() << ": " << settings.width << "x" << settings.height << ", "
            << settings.spp << " spp, " << format_duration(stats.seconds) << ", "
            << (stats.seconds > 0 ? rays / stats.seconds / 1e6 : 0.0) << " Mrays/s (" << stats.camera_rays
            << " camera + " << stats.shadow_rays << " shadow rays)";
    std::cerr << summary.str() << "\n";
  }
  return 0;
}

}  // namespace

std::function<int()> add_render_command(CLI::App& app) {
  auto arguments = std::make_shared<RenderArguments>();
  CLI::App* command = app.add_subcommand("render", "Render a scene to an image (PNG, EXR with AOVs, TIFF).");
  add_scene_arguments(*command, arguments->scene);
  command->add_option("-o,--output", arguments->output,
                      "Output image; the format follows the extension: .png (8-bit sRGB + alpha), .exr (linear,\n"
                      "multi-layer with AOVs), .tif (16-bit sRGB). Default: SCENE-NAME.png in the current folder.");
  command->add_option("--size", arguments->size, "Image size, e.g. 1920x1080 (sets render.width and render.height).")
      ->type_name("WxH");
  command->add_option("--spp", arguments->spp, "Samples per pixel (sets render.spp).")->type_name("N");
  command->add_option("--seed", arguments->seed, "Sample seed (sets render.seed).")->type_name("N");
  command->add_option("--threads", arguments->threads, "Worker threads; 0 = all cores. The image is identical for any value.")
      ->type_name("N");
  command->add_option("--look", arguments->look, "Render every object with this look (phong, ...), ignoring its style's look.")
      ->type_name("NAME");
  command->add_option("--aov", arguments->aovs,
                      "Comma-separated AOVs to add as EXR layers: N (normal), P (position), Z (camera distance), uv,\n"
                      "objectid, and each look's own (see docs).")
      ->type_name("LIST");
  command->add_flag("-q,--quiet", arguments->quiet, "Print nothing but errors.");
  command->add_option("--progress", arguments->progress,
                      "auto (a bar on a terminal, ALF_PROGRESS lines when stdout is not a terminal), bar, alf, none.")
      ->type_name("MODE");
  command->footer(
      "Examples:\n"
      "  limner render -o out/demo.png\n"
      "  limner render scene.json --size 1920x1080 --spp 16 -o shot.png\n"
      "  limner render scene.json -o shot.exr --aov N,Z,objectid\n"
      "  limner render scene.json --set objects.0.transform.rotate=[0,45,0] --set render.paper=#fffaf0\n"
      "Exit codes: 0 done, 2 bad input or usage (nothing written), 1 a failure while rendering.");
  return [arguments] { return run_render(*arguments); };
}

}  // namespace limner::app
