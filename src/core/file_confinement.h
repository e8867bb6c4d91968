// Keeping file reads inside one folder: the preview server lets a browser
// edit the scene, so the files the scene names — and the files those name in
// turn (a glTF file's buffers and images, an OBJ's material library) — must
// not reach outside the scene's folder. JsonDocument checks the paths a scene
// names; importers check what they open themselves against the folder made
// active on the current thread by ScopedFileConfinement.
#pragma once

#include <filesystem>

namespace limner {

// `path` made absolute with "..", "." and symbolic links resolved as far as
// it exists (lexically normalised when that fails).
std::filesystem::path canonical_path(const std::filesystem::path& path);

// `file` (made absolute, "..", and symbolic links resolved as far as they
// exist) lies inside `folder`, which is itself canonical.
bool path_inside_folder(const std::filesystem::path& file, const std::filesystem::path& folder);

// While one exists, confined_folder() on this thread is `folder` (empty: no confinement).
class ScopedFileConfinement {
 public:
  explicit ScopedFileConfinement(std::filesystem::path folder);
  ~ScopedFileConfinement();
  ScopedFileConfinement(const ScopedFileConfinement&) = delete;
  ScopedFileConfinement& operator=(const ScopedFileConfinement&) = delete;

 private:
  std::filesystem::path previous_;
};

const std::filesystem::path& confined_folder();
// True when no confinement is active or `file` lies inside the active folder.
bool file_allowed(const std::filesystem::path& file);

}  // namespace limner
