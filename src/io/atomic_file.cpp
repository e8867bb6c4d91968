#include "io/atomic_file.h"

#include "core/error.h"

#include <unistd.h>

#include <atomic>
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

}  // namespace limner
