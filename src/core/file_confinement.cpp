#include "core/file_confinement.h"

namespace limner {

namespace {

thread_local std::filesystem::path active_folder;

}  // namespace

bool path_inside_folder(const std::filesystem::path& file, const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::path resolved = fs::weakly_canonical(fs::absolute(file), error);
  if (error) resolved = fs::absolute(file).lexically_normal();
  const fs::path inside = resolved.lexically_relative(folder);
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
