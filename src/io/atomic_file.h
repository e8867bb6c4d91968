// Writing a file so that it either appears whole or not at all: the writer
// fills a temporary file in the destination's folder, and commit() renames it
// over the destination (rename within one file system is atomic on POSIX).
// A failure before commit() leaves an existing destination untouched and no
// temporary file behind. Used by the image writers; scene saving and video
// encoding reuse it.
#pragma once

#include <filesystem>
#include <span>
#include <string>

namespace limner {

// A fresh temporary name next to `destination`, hidden and keeping the real
// extension last so tools that pick a format by extension still work:
// "out/shot.0001.png" → "out/.shot.0001.limner-tmp-<pid>-<counter>.png".
// Unique within this process (a counter) and across processes (the pid).
std::filesystem::path temporary_path_for(const std::filesystem::path& destination);

class AtomicOutputPath {
 public:
  explicit AtomicOutputPath(std::filesystem::path destination);
  // Removes the temporary file unless commit() succeeded.
  ~AtomicOutputPath();

  AtomicOutputPath(const AtomicOutputPath&) = delete;
  AtomicOutputPath& operator=(const AtomicOutputPath&) = delete;
  AtomicOutputPath(AtomicOutputPath&& other) noexcept;
  AtomicOutputPath& operator=(AtomicOutputPath&&) = delete;

  // Where the writer writes (the file need not exist until commit()).
  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& destination() const { return destination_; }
  bool committed() const { return committed_; }

  // Renames the temporary file over the destination. On failure removes the
  // temporary file and throws limner::Error (ErrorKind::RenderFailure) located
  // at the destination.
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// A verified write of `bytes` as the whole new content of `destination`: into
// a temporary next to it, every write() checked, flushed to the disk
// (fdatasync), closed (a network file system may report an error only then), and
// its size on disk compared with `bytes`; only then renamed over the
// destination. Any failure (a full disk, a file size limit, an I/O error)
// throws a RenderFailure at the destination, "cannot write WHAT: reason",
// leaves an existing destination untouched and removes the temporary.
void write_file_atomically(const std::filesystem::path& destination, std::span<const unsigned char> bytes,
                           const std::string& what);

}  // namespace limner
