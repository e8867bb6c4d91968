// `limner render`: one image, a frame sequence, a farm task's chunk of one,
// or a video. Every frame is loaded from a copy of the scene document with
// the animation evaluated at that frame, built into a RenderScene (the
// view-independent preparation of its meshes comes from the command's one
// PreparationCache after the first frame), rendered and written atomically.
#include "app/commands.h"
#include "app/interrupt.h"
#include "app/preparation_stats.h"
#include "app/render_arguments.h"
#include "app/whole_number_option.h"

#include "core/stop_request.h"
#include "io/frame_list.h"
#include "io/frame_path_pattern.h"
#include "io/image_writer.h"
#include "io/progress.h"
#include "io/stale_temporaries.h"
#include "io/video_encoder.h"
#include "lines/svg_document.h"
#include "look/look_name_check.h"
#include "render/renderer.h"
#include "render/scene_lines.h"
#include "render/shot.h"
#include "scene/scene_loader.h"

#include <tbb/global_control.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

namespace limner::app {

namespace {

namespace fs = std::filesystem;

std::string default_output(const SceneArguments& scene) {
  if (scene.scene.empty()) return "demo.png";
  return fs::path(scene.scene).stem().string() + ".png";
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The farm task's chunk index: --index, else SLURM_ARRAY_TASK_ID (a Slurm
// job array), else JOB_COMPLETION_INDEX (a Kubernetes Indexed Job).
std::optional<long long> chunk_index(const RenderArguments& arguments, SourceLocation& where) {
  if (arguments.index) {
    where = SourceLocation{"--index " + std::to_string(*arguments.index)};
    return arguments.index;
  }
  for (const char* variable : {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"}) {
    const char* value = std::getenv(variable);
    if (!value || !*value) continue;
    where = SourceLocation{std::string(variable) + "=" + value};
    char* end = nullptr;
    const long long index = std::strtoll(value, &end, 10);
    if (*end != '\0') throw_input_error(where, std::string(variable) + " must be a chunk index (0, 1, 2…)");
    return index;
  }
  return std::nullopt;
}

// Where the time of a sequence went, and what its preparation cache did.
struct SequenceStats {
  int rendered = 0;
  int skipped = 0;
  double load = 0.0, prepare = 0.0, render = 0.0, write = 0.0, encode = 0.0;
  // (the mesh's source as the scene names it, its name, the level it was traced at) → frames
  std::map<std::tuple<std::string, std::string, int>, int> frames_at_level;

  void count_meshes(const SceneDesc& scene, const std::vector<int>& levels) {
    std::set<std::tuple<std::string, std::string, int>> in_frame;
    for (size_t i = 0; i < scene.objects.size(); ++i)
      if (scene.objects[i].mesh)
        in_frame.insert({scene.objects[i].mesh_source, scene.objects[i].mesh->name, levels.at(i)});
    for (const auto& mesh : in_frame) ++frames_at_level[mesh];
  }

  void print(std::ostream& out, double total_seconds, const PreparationCache& cache) const {
    out << "limner: stats: " << rendered << (rendered == 1 ? " frame" : " frames") << " rendered, " << skipped
        << " skipped, " << format_duration(total_seconds) << " in all\n";
    out << "  time: load " << format_duration(load) << " (scene read and animated), prepare " << format_duration(prepare)
        << " (subdivision, ray-tracing structure, looks' preparation), render " << format_duration(render)
        << ", write " << format_duration(write);
    if (encode > 0.0) out << ", encode " << format_duration(encode);
    out << "\n";
    for (const auto& [mesh, frames] : frames_at_level)
      out << "  mesh " << std::get<0>(mesh) << " (" << std::get<1>(mesh) << "), subdivision level " << std::get<2>(mesh)
          << ": in " << frames << " of " << rendered << " frames\n";
    print_preparation_stats(out, cache);
  }
};

// Forwards the renderer's pixel counts to a progress reporter in thousandths of a frame.
class FrameProgress {
 public:
  static constexpr int64_t kUnitsPerFrame = 1000;
  FrameProgress(ProgressReporter& reporter, int64_t pixels) : reporter_(reporter), pixels_(std::max<int64_t>(pixels, 1)) {}
  void advance(int64_t pixels) {
    const int64_t done = done_.fetch_add(pixels) + pixels;
    const int64_t units = std::min(kUnitsPerFrame, done * kUnitsPerFrame / pixels_);
    int64_t reported = reported_.load();
    while (units > reported && !reported_.compare_exchange_weak(reported, units)) {
    }
    if (units > reported) reporter_.advance(units - reported);
  }
  // The rest of the frame's units (a frame always counts whole once done).
  void finish() { advance(pixels_); }

 private:
  ProgressReporter& reporter_;
  int64_t pixels_;
  std::atomic<int64_t> done_{0};
  std::atomic<int64_t> reported_{0};
};

// --skip-existing resumes a sequence: the temporaries a killed run left of its frames go first.
void remove_stale_temporaries_of(const std::vector<int>& frames, const FramePathPattern& pattern, bool quiet) {
  std::vector<fs::path> paths;
  paths.reserve(frames.size());
  for (const int frame : frames) paths.push_back(pattern.path_for(frame));
  const size_t removed = remove_stale_temporaries(paths);
  if (removed > 0 && !quiet)
    std::cerr << "limner: removed " << removed << " temporary " << (removed == 1 ? "file" : "files")
              << " that an interrupted run left\n";
}

// Stopped by SIGINT/SIGTERM between or inside frames: every frame written is
// whole, the one in progress left nothing; 128 + the signal, as a shell reports it.
int report_interrupt(int signal, int rendered, size_t planned) {
  std::cerr << "\nlimner: stopped by " << interrupt_name(signal) << " after " << rendered << " of " << planned
            << (planned == 1 ? " frame" : " frames") << "; no partial file is left (resume with --skip-existing)\n";
  return 128 + signal;
}

// The checks check_output_path makes but the image format's, for an SVG output.
void check_svg_output(const fs::path& path, const SourceLocation& where) {
  if (path.extension() != ".svg") throw_input_error(where, "the SVG output must end in .svg");
  std::error_code error;
  if (fs::is_directory(path, error)) throw_input_error(where, "output path '" + path.string() + "' is a folder, not a file");
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (!fs::is_directory(folder, error))
    throw_input_error(where, "the folder '" + folder.string() + "' for output '" + path.string() + "' does not exist");
}

// --svg-fill: none, material (each object's material colour) or a colour.
SvgOptions svg_options(const std::string& fill) {
  SvgOptions options;
  if (fill == "none") return options;
  if (fill == "material") {
    options.fill = SvgFill::Material;
    return options;
  }
  if (!parse_hex_color(fill, options.fill_color))
    throw_input_error(SourceLocation{"--svg-fill " + fill}, "expected none, material or a colour #rrggbb");
  options.fill = SvgFill::Fixed;
  return options;
}

int run_render(const RenderArguments& arguments, const std::string& svg, const std::string& svg_fill) {
  catch_interrupts();
  const auto job_start = std::chrono::steady_clock::now();
  const std::vector<std::string> extra = option_overrides(arguments);
  std::vector<std::string> overrides = scene_overrides(arguments.scene);
  overrides.insert(overrides.end(), extra.begin(), extra.end());

  const ProgressMode requested = parse_progress_mode(arguments.progress, SourceLocation{"--progress " + arguments.progress});
  const std::string output_text = arguments.output.empty() ? default_output(arguments.scene) : arguments.output;
  const SourceLocation output_where{"-o " + output_text};
  const bool video = is_video_path(output_text);
  // -o NAME.svg: only the line drawing, no image.
  const bool svg_only = fs::path(output_text).extension() == ".svg";
  const std::vector<std::string> aovs = split_list(arguments.aovs);
  check_look_name(arguments.look, SourceLocation{"--look " + arguments.look});

  // Everything that can be checked without rendering is checked first.
  fs::path ffmpeg;
  if (video) {
    if (arguments.skip_existing || arguments.chunk || arguments.index)
      throw_input_error(output_where, "a video is encoded from all its frames in one run: for a resumable or farmed "
                                      "render write an image sequence (-o frames/shot.####.png) and encode it afterwards");
    if (!aovs.empty())
      throw_input_error(SourceLocation{"--aov " + arguments.aovs}, "AOVs are written as layers of OpenEXR files: use -o NAME.####.exr");
    ffmpeg = require_ffmpeg(output_where);
  }
  const FramePathPattern pattern(video ? std::string("frame.png") : output_text, output_where);
  const SourceLocation svg_where{"--svg " + svg};
  std::optional<FramePathPattern> svg_pattern;
  if (!svg.empty()) {
    if (svg_only) throw_input_error(svg_where, "-o already writes SVG; --svg is for an SVG beside an image");
    if (video) throw_input_error(svg_where, "--svg writes one SVG per frame: render an image sequence, not a video");
    svg_pattern.emplace(svg, svg_where);
  }
  if (svg_only && !aovs.empty())
    throw_input_error(SourceLocation{"--aov " + arguments.aovs}, "an SVG holds only the lines: AOVs need -o NAME.exr");
  const SvgOptions svg_style = svg_options(svg_fill);
  if (svg_style.fill != SvgFill::None && !svg_only && svg.empty())
    throw_input_error(SourceLocation{"--svg-fill " + svg_fill}, "--svg-fill is for SVG output: -o NAME.svg or --svg NAME.svg");
  if (!video && !svg_only) {
    const ImageFormat format = image_format_for(pattern.path_for(0), output_where);
    if (!aovs.empty() && format != ImageFormat::Exr)
      throw_input_error(SourceLocation{"--aov " + arguments.aovs}, "AOVs are written as layers of an OpenEXR file: use -o NAME.exr");
  }
  if (arguments.exr_multipart && (video || svg_only || image_format_for(pattern.path_for(0), output_where) != ImageFormat::Exr))
    throw_input_error(SourceLocation{"--exr-multipart"}, "--exr-multipart is for OpenEXR output: use -o NAME.exr");
  const std::shared_ptr<const OutputColorspace> output_colorspace =
      arguments.output_colorspace.empty()
          ? nullptr
          : OutputColorspace::find(arguments.output_colorspace, "",
                                   SourceLocation{"--output-colorspace " + arguments.output_colorspace});

  // One for the whole sequence: frame 2 reuses what frame 1 imported and prepared.
  PreparationCache cache;
  Shot shot(arguments.scene.scene.empty() ? demo_scene_document() : read_scene_document(arguments.scene.scene),
            overrides, &cache);
  const Animation& animation = shot.animation();

  std::vector<int> frames;
  if (arguments.frames_given) {
    frames = parse_frame_list(arguments.frames, SourceLocation{"--frames " + arguments.frames});
  } else if (video) {
    frames = shot.animation_frames();
  } else {
    frames.push_back(animation.first_frame);
  }
  // The automatic camera is fitted once over the whole shot (every frame of
  // --frames, before a farm task takes its chunk), so it does not zoom as the
  // objects move and every task of a farm job frames alike.
  shot.fit_camera_over(frames);
  SourceLocation index_where{"--index"};
  const std::optional<long long> index = arguments.chunk ? chunk_index(arguments, index_where) : arguments.index;
  if (arguments.chunk || arguments.index) {
    if (!arguments.chunk) throw_input_error(SourceLocation{"--index"}, "--index needs --chunk N (frames per chunk)");
    if (!index)
      throw_input_error(SourceLocation{"--chunk " + std::to_string(*arguments.chunk)},
                        "--chunk needs the chunk's index: --index I, or SLURM_ARRAY_TASK_ID / JOB_COMPLETION_INDEX "
                        "in the environment");
    frames = chunk_of(frames, *index, *arguments.chunk, index_where);
  }
  if (!video && frames.size() > 1 && !pattern.has_frame_number())
    throw_input_error(output_where, "a sequence of " + std::to_string(frames.size()) +
                                        " frames needs the frame number in the output name: write it as a run of '#' "
                                        "(shot.####.png) or %04d");
  if (svg_pattern && frames.size() > 1 && !svg_pattern->has_frame_number())
    throw_input_error(svg_where, "a sequence writes one SVG per frame: put the frame number in its name (lines.####.svg)");
  if (svg_pattern) check_svg_output(svg_pattern->path_for(frames.front()), svg_where);
  if (video) check_video_output_path(output_text, output_where);
  else if (svg_only) check_svg_output(pattern.path_for(frames.front()), output_where);
  else check_output_path(pattern.path_for(frames.front()), output_where);

  std::unique_ptr<VideoFrameFolder> video_frames;
  if (video) video_frames = std::make_unique<VideoFrameFolder>(output_text);
  auto frame_path = [&](size_t position) {
    return video ? video_frames->frame_path(int(position)) : pattern.path_for(frames[position]);
  };
  std::vector<size_t> to_render;
  SequenceStats stats;
  if (arguments.skip_existing && !video) remove_stale_temporaries_of(frames, pattern, arguments.quiet);
  for (size_t i = 0; i < frames.size(); ++i) {
    std::error_code error;
    if (arguments.skip_existing && fs::exists(frame_path(i), error)) ++stats.skipped;
    else to_render.push_back(i);
  }

  std::unique_ptr<tbb::global_control> thread_limit;
  if (arguments.threads > 0)
    thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, arguments.threads);
  const std::string label = frames.size() == 1 && !video ? "rendering " + pattern.path_for(frames.front()).filename().string()
                                                         : "rendering " + std::to_string(to_render.size()) + " frames";
  ProgressReporter progress(arguments.quiet ? ProgressMode::None : requested,
                            int64_t(to_render.size()) * FrameProgress::kUnitsPerFrame, label);
  RenderSceneOptions scene_options;
  scene_options.look_override = arguments.look;
  scene_options.cache = &cache;

  bool aovs_checked = false;
  std::set<std::string> warned;  // warning kinds printed
  Rgb video_background = Rgb(1.0f, 1.0f, 1.0f);  // the first frame's, for padding an odd size
  // A slow phase (subdivision, preparation, a BVH build, media passes, lines)
  // that sees the stop request throws StopRequested: nothing of the frame was written.
  try {
    for (const size_t position : to_render) {
      if (interrupt_signal()) break;
      const int frame = frames[position];
      const fs::path path = frame_path(position);
      auto start = std::chrono::steady_clock::now();
      const SceneDesc scene = shot.load_frame(frame);
      stats.load += seconds_since(start);
      if (!arguments.quiet) print_scene_warnings(scene, warned);

      start = std::chrono::steady_clock::now();
      cache.begin_render();
      const RenderScene render_scene(scene, scene_options);
      stats.count_meshes(scene, render_scene.levels());
      if (!aovs_checked) {
        check_aov_names(render_scene, aovs, SourceLocation{"--aov " + arguments.aovs});
        if ((svg_only || svg_pattern) && !scene_has_lines(render_scene))
          throw_input_error(svg_only ? output_where : svg_where,
                            "no style draws lines: give a style a \"lines\" object or render with --look lines "
                            "(docs/lines.md)");
      }
      aovs_checked = true;
      stats.prepare += seconds_since(start);

      const RenderSettings& settings = scene.render;
      if (position == to_render.front()) video_background = settings.background;
      FrameProgress frame_progress(progress, int64_t(settings.width) * settings.height);
      RenderOptions options;
      options.threads = arguments.threads;
      options.frame = animation.sample_frame(frame);
      options.aovs = video ? std::vector<std::string>{} : aovs;
      options.on_progress = [&frame_progress](int64_t pixels) { frame_progress.advance(pixels); };
      options.cancelled = [] { return interrupt_signal() != 0; };
      // `motion` compares with the scene one frame before and after.
      std::unique_ptr<ShotFrame> previous_frame, next_frame;
      if (std::find(options.aovs.begin(), options.aovs.end(), "motion") != options.aovs.end()) {
        start = std::chrono::steady_clock::now();
        std::tie(previous_frame, next_frame) = shot.neighbour_frames(frame, scene_options, options);
        stats.prepare += seconds_since(start);
      }
      if (svg_only) {
        start = std::chrono::steady_clock::now();
        const LineDrawing drawing = draw_scene_lines(render_scene, render_scene.camera(), arguments.threads);
        frame_progress.finish();
        stats.render += seconds_since(start);
        start = std::chrono::steady_clock::now();
        write_svg(path, drawing, svg_style);
        stats.write += seconds_since(start);
        ++stats.rendered;
        if (!arguments.quiet && progress.mode() != ProgressMode::Bar)
          std::cerr << "limner: wrote " << path.string() << ": " << drawing.strokes.size() << " strokes\n";
        continue;
      }
      RenderStats render_stats;
      start = std::chrono::steady_clock::now();
      std::optional<ImageBuffer> rendered;
      try {
        rendered.emplace(render_image(render_scene, options, &render_stats));
      } catch (const RenderCancelled&) {
        break;  // SIGINT or SIGTERM: nothing of this frame was written
      }
      const ImageBuffer& image = *rendered;
      frame_progress.finish();
      stats.render += seconds_since(start);

      start = std::chrono::steady_clock::now();
      WriteOptions write_options = frame_write_options(scene, frame);
      write_options.exr_multipart = arguments.exr_multipart;
      write_options.colorspace = output_colorspace;
      write_image(path, image, write_options);
      // The same strokes render_image drew: line drawing is deterministic.
      if (svg_pattern)
        write_svg(svg_pattern->path_for(frame), draw_scene_lines(render_scene, render_scene.camera(), arguments.threads),
                  svg_style);
      stats.write += seconds_since(start);
      ++stats.rendered;

      if (!arguments.quiet) {
        const double rays = double(render_stats.camera_rays + render_stats.shadow_rays);
        std::ostringstream summary;
        summary.precision(3);
        summary << "limner: wrote " << (video ? "frame " + std::to_string(frame) + " of " + output_text : path.string());
        if (!video && frames.size() > 1) summary << " (frame " << frame << ")";
        summary << ": " << settings.width << "x" << settings.height << ", " << settings.spp << " spp, "
                << format_duration(render_stats.seconds) << ", "
                << (render_stats.seconds > 0 ? rays / render_stats.seconds / 1e6 : 0.0) << " Mrays/s ("
                << render_stats.camera_rays << " camera + " << render_stats.shadow_rays << " shadow rays)";
        // A bar owns its line until it finishes; per-frame lines would break it.
        if (progress.mode() != ProgressMode::Bar || to_render.size() == 1) std::cerr << summary.str() << "\n";
      }
    }
  } catch (const StopRequested&) {
  }
  if (const int signal = interrupt_signal()) return report_interrupt(signal, stats.rendered, to_render.size());
  progress.finish();

  if (video) {
    const auto start = std::chrono::steady_clock::now();
    VideoOptions video_options;
    video_options.fps = animation.fps;
    video_options.pad_color = video_background;
    encode_video(ffmpeg, *video_frames, int(frames.size()), output_text, video_options);
    stats.encode = seconds_since(start);
    if (!arguments.quiet)
      std::cerr << "limner: wrote " << output_text << ": " << frames.size() << " frames at " << animation.fps
                << " fps (H.264, yuv420p)\n";
  }
  if (!arguments.quiet && stats.skipped > 0)
    std::cerr << "limner: skipped " << stats.skipped << (stats.skipped == 1 ? " frame" : " frames")
              << " already written (--skip-existing)\n";
  if (arguments.stats) stats.print(std::cerr, seconds_since(job_start), cache);
  return 0;
}

}  // namespace

std::function<int()> add_render_command(CLI::App& app) {
  auto arguments = std::make_shared<RenderArguments>();
  CLI::App* command = app.add_subcommand("render", "Render a scene to an image, a frame sequence or a video.");
  add_image_options(*command, *arguments);
  command->add_option("-o,--output", arguments->output,
                      "Output; the format follows the extension: .png (8-bit sRGB + alpha), .jpg/.jpeg (8-bit\n"
                      "sRGB over the background, quality 90), .exr (linear, multi-layer with AOVs), .tif (16-bit\n"
                      "sRGB), .mp4 (H.264 video through ffmpeg). A failed write exits 1 and keeps the old file.\n"
                      "For a sequence each run of '#' is the frame number zero-padded to its length\n"
                      "(shot.####.exr), as is printf's %04d. Default: SCENE-NAME.png in the current folder.\n"
                      ".svg writes only the line drawing (styles with \"lines\", or --look lines): docs/lines.md.");
  auto svg = std::make_shared<std::string>();
  command->add_option("--svg", *svg,
                      "Also write the line drawing as SVG (paths in image coordinates, one group per object and\n"
                      "line type), e.g. --svg lines.svg; for a sequence put the frame number in it (lines.####.svg).")
      ->type_name("PATH");
  auto svg_fill = std::make_shared<std::string>("none");
  command->add_option("--svg-fill", *svg_fill,
                      "Fill each object's closed outline in the SVG under the lines: none (default), material (the\n"
                      "object's material colour, white without one) or a colour (#rrggbb); far objects first.")
      ->type_name("FILL");
  CLI::Option* frames = command->add_option("--frames", arguments->frames,
                      "Frames to render: 1-48, 1,3,5-9, 1001-1100x4 (every 4th). Default: the scene's first frame;\n"
                      "for a video, every frame of the scene's animation.frames.")
      ->type_name("SPEC");
  command->add_flag("--skip-existing", arguments->skip_existing,
                    "Skip frames whose file already exists, so an interrupted job resumes (frames are written\n"
                    "atomically: a file that exists is whole). Temporary files a killed run left of these\n"
                    "frames are removed.");
  command->add_option("--chunk", arguments->chunk, "Render only one chunk of N frames of --frames (for render farms).")
      ->type_name("N")
      ->check(whole_number(1, std::numeric_limits<int>::max()));
  command->add_option("--index", arguments->index,
                      "The chunk to render, 0-based: chunk I is elements [I*N, I*N+N) of the --frames list.\n"
                      "Default: $SLURM_ARRAY_TASK_ID, else $JOB_COMPLETION_INDEX (Kubernetes Indexed Jobs).")
      ->type_name("I")
      ->check(whole_number(0, std::numeric_limits<long long>::max()));
  command->add_flag("--stats", arguments->stats,
                    "Report where the time went (load, prepare, render, write) and, per kind of preparation (imports,\n"
                    "subdivision, bvh, surfaces, media noise, brushes), the cache's entries, bytes, hits, misses,\n"
                    "builds, time building and evictions (to stderr, after the render).");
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
      "  limner render scene.json --set render.effects=false      # watercolor without paper grain and media\n"
      "  limner render scene.json --set render.background_alpha=0 # transparent, for compositing\n"
      "  limner render shot.json --frames 1-48 -o frames/shot.####.png --skip-existing\n"
      "  limner render shot.json --frames 1001-1100 --chunk 10 --index 3 -o frames/shot.####.exr\n"
      "  limner render shot.json -o film.mp4\n"
      "  limner render scene.json --look lines -o drawing.svg\n"
      "  limner render scene.json -o shot.png --svg shot.svg\n"
      "  limner render scene.json --look lines -o drawing.svg --svg-fill material\n"
      "Exit codes: 0 done, 2 bad input or usage (nothing written; retrying cannot help), 1 a failure while\n"
      "rendering (worth retrying), 130/143 stopped by SIGINT/SIGTERM (no partial file left).\n"
      "Animation and sequences: docs/animation.md; render farms: docs/farm.md; bad input and signals: docs/reliability.md\n"
      "Lines and SVG: docs/lines.md");
  return [arguments, frames, svg, svg_fill] {
    // --frames "" is an empty list (an error), not the default frame.
    arguments->frames_given = frames->count() > 0;
    return run_render(*arguments, *svg, *svg_fill);
  };
}

}  // namespace limner::app
