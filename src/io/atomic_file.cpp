#include "io/atomic_file.h"

#include "core/error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <cstdint>
#include <string>
#include <system_error>

namespace limner {

std::filesystem::path temporary_path_for(const std::filesystem::path& destination) {
  static std::atomic<std::uint64_t> counter{0};
  const std::uint64_t number = counter.fetch_add(1, std::memory_order_relaxed);
  const std::string name = "." + destination.stem().string() + ".limner-tmp-" +
                           std::to_string(::getpid()) + "-" + std::to_string(number) +
                           destination.extension().string();
  return destination.parent_path() / name;
}

AtomicOutputPath::AtomicOutputPath(std::filesystem::path destination)
    : destination_(std::move(destination)), temporary_(temporary_path_for(destination_)) {}

AtomicOutputPath::AtomicOutputPath(AtomicOutputPath&& other) noexcept
    : destination_(std::move(other.destination_)),
      temporary_(std::move(other.temporary_)),
      committed_(other.committed_) {
  other.committed_ = true;  // the moved-from object no longer owns a temporary file
}

AtomicOutputPath::~AtomicOutputPath() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicOutputPath::commit() {
  std::error_code error;
  std::filesystem::rename(temporary_, destination_, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    throw Error(ErrorKind::RenderFailure, SourceLocation{destination_.string(), 0, 0, {}},
                "cannot move the finished file into place: " + error.message());
  }
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& destination, std::span<const unsigned char> bytes,
                           const std::string& what) {
  AtomicOutputPath output(destination);
  auto fail = [&](const std::string& reason) {
    throw Error(ErrorKind::RenderFailure, SourceLocation{destination.string(), 0, 0, {}},
                "cannot write " + what + ": " + reason);
  };
  const int descriptor = ::open(output.temporary().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (descriptor < 0) fail(std::strerror(errno));
  size_t written = 0;
  int error = 0;
  while (written < bytes.size() && !error) {
    const ssize_t count = ::write(descriptor, bytes.data() + written, bytes.size() - written);
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) error = errno;
    else if (count == 0) error = EIO;  // no progress: never loop forever
    else written += size_t(count);
  }
  if (!error && ::fdatasync(descriptor) != 0 && errno != EINVAL) error = errno;  // EINVAL: cannot be synced
  struct stat status {};
  if (!error && ::fstat(descriptor, &status) != 0) error = errno;
  if (::close(descriptor) != 0 && !error) error = errno;
  if (error) fail(std::strerror(error));
  if (std::uintmax_t(status.st_size) != bytes.size())
    fail("the file has " + std::to_string(status.st_size) + " bytes on disk instead of " +
         std::to_string(bytes.size()));
  output.commit();
}

}  // namespace limner
