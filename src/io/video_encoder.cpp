#include "io/video_encoder.h"

#include "io/atomic_file.h"
#include "io/child_process.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <fstream>

namespace limner {

namespace fs = std::filesystem;

bool is_video_path(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return extension == ".mp4";
}

fs::path require_ffmpeg(const SourceLocation& where) {
  const fs::path ffmpeg = find_program("ffmpeg");
  if (ffmpeg.empty())
    throw_input_error(where, "writing a video needs the ffmpeg program, and none is on PATH: install it "
                             "(Debian: apt-get install ffmpeg) or write an image sequence, e.g. -o frames/shot.####.png");
  return ffmpeg;
}

void check_video_output_path(const fs::path& path, const SourceLocation& where) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw_input_error(where, "'" + path.string() + "' is a folder, not a video file");
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (!fs::is_directory(folder, error))
    throw_input_error(where, "cannot write '" + path.string() + "': the folder '" + folder.string() + "' does not exist");
  const fs::path probe = temporary_path_for(path);
  { std::ofstream(probe) << ""; }
  if (!fs::exists(probe, error))
    throw_input_error(where, "cannot write '" + path.string() + "': cannot create files in '" + folder.string() + "'");
  fs::remove(probe, error);
}

VideoFrameFolder::VideoFrameFolder(const fs::path& video) {
  static std::atomic<unsigned> counter{0};
  const fs::path folder = video.parent_path().empty() ? fs::path(".") : video.parent_path();
  folder_ = folder / ("." + video.stem().string() + ".limner-frames-" + std::to_string(::getpid()) + "-" +
                      std::to_string(counter++));
  std::error_code error;
  fs::create_directories(folder_, error);
  if (error) throw_render_error("cannot create the frame folder '" + folder_.string() + "': " + error.message());
}

VideoFrameFolder::~VideoFrameFolder() {
  std::error_code error;
  fs::remove_all(folder_, error);
}

fs::path VideoFrameFolder::frame_path(int index) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame.%06d.png", index);
  return folder_ / name;
}

fs::path VideoFrameFolder::frame_pattern() const { return folder_ / "frame.%06d.png"; }

void encode_video(const fs::path& ffmpeg, const VideoFrameFolder& frames, int count, const fs::path& output,
                  const VideoOptions& options) {
  if (count < 1) throw_render_error("a video needs at least one frame");
  AtomicOutputPath target(output);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", options.fps);
  const std::string pad = "pad=ceil(iw/2)*2:ceil(ih/2)*2:0:0:color=0x" + format_hex_color(options.pad_color).substr(1);
  const std::vector<std::string> arguments = {
      "-hide_banner", "-nostdin", "-loglevel", "error", "-y",
      "-framerate", rate, "-start_number", "0", "-i", frames.frame_pattern().string(),
      "-frames:v", std::to_string(count),
      "-vf", pad, "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", std::to_string(options.crf),
      "-r", rate, "-movflags", "+faststart", "-f", "mp4", target.temporary().string()};
  const ProgramResult result = run_program(ffmpeg, arguments);
  if (result.exit_code != 0) {
    std::string message = result.output;
    if (message.size() > 2000) message = "…" + message.substr(message.size() - 2000);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    throw_render_error("ffmpeg could not encode '" + output.string() + "' (exit " + std::to_string(result.exit_code) +
                       ")" + (message.empty() ? "" : ": " + message));
  }
  target.commit();
}

}  // namespace limner
