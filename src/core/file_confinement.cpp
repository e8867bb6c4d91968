#include "core/file_confinement.h"

namespace limner {

namespace {

thread_local std::filesystem::path active_folder;

}  // namespace

std::filesystem::path canonical_path(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::path resolved = std::filesystem::weakly_canonical(std::filesystem::absolute(path), error);
  return error ? std::filesystem::absolute(path).lexically_normal() : resolved;
}

bool path_inside_folder(const std::filesystem::path& file, const std::filesystem::path& folder) {
  const std::filesystem::path inside = canonical_path(file).lexically_relative(folder);
  return !inside.empty() && *inside.begin() != ".." && inside != ".";
}

ScopedFileConfinement::ScopedFileConfinement(std::filesystem::path folder) : previous_(active_folder) {
  active_folder = std::move(folder);
}

ScopedFileConfinement::~ScopedFileConfinement() { active_folder = previous_; }

const std::filesystem::path& confined_folder() { return active_folder; }

bool file_allowed(const std::filesystem::path& file) {
  return active_folder.empty() || path_inside_folder(file, active_folder);
}

}  // namespace limner
