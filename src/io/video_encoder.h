// Video output through the ffmpeg program (DESIGN.md §2): the frames are
// rendered as PNG files into a hidden folder next to the video, then encoded
// as H.264 in 4:2:0 (yuv420p, what every player and browser decodes) at the
// scene's frame rate, written to a temporary file and renamed (atomic, like
// every limner output). Odd image sizes are padded by one pixel of the
// background colour (4:2:0 needs even sizes).
#pragma once

#include "core/color.h"
#include "core/error.h"

#include <filesystem>
#include <string>

namespace limner {

// Whether `path` names a video limner writes (.mp4, any case).
bool is_video_path(const std::filesystem::path& path);

// ffmpeg as found on PATH. Its absence is a BadInput error at `where`,
// raised before anything is rendered.
std::filesystem::path require_ffmpeg(const SourceLocation& where);

// Checks that a video can be written at `path`: the folder exists and a file
// can be created there, and `path` is not a folder. BadInput at `where` otherwise.
void check_video_output_path(const std::filesystem::path& path, const SourceLocation& where);

// A hidden folder next to the video for its frames, removed with everything
// in it when destroyed: "out/film.mp4" → "out/.film.limner-frames-<pid>-<n>/".
class VideoFrameFolder {
 public:
  explicit VideoFrameFolder(const std::filesystem::path& video);
  ~VideoFrameFolder();
  VideoFrameFolder(const VideoFrameFolder&) = delete;
  VideoFrameFolder& operator=(const VideoFrameFolder&) = delete;

  const std::filesystem::path& folder() const { return folder_; }
  // The file of the video's `index`-th frame (0-based, in playing order).
  std::filesystem::path frame_path(int index) const;
  // The same as a printf pattern, which ffmpeg reads.
  std::filesystem::path frame_pattern() const;

 private:
  std::filesystem::path folder_;
};

struct VideoOptions {
  double fps = 24.0;
  Rgb pad_color = Rgb(1.0f, 1.0f, 1.0f);  // linear; fills the padding of an odd size
  int crf = 18;                            // x264 constant rate factor: 18 is visually lossless
};

// Encodes frames 0 … count−1 of `frames` into `output`. A failure of ffmpeg is
// a RenderFailure carrying the end of its messages; `output` is then untouched.
void encode_video(const std::filesystem::path& ffmpeg, const VideoFrameFolder& frames, int count,
                  const std::filesystem::path& output, const VideoOptions& options = {});

}  // namespace limner
