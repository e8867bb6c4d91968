// Input files must be regular files: a FIFO named scene.json would block a
// reader forever, a device would feed it without end.
#pragma once

#include "core/error.h"

#include <filesystem>
#include <string>

namespace limner {

// Throws BadInput at `where`, naming the file as `what` ("scene", "mesh file"),
// when `file` is missing, a folder, or not a regular file (after symlinks).
void require_regular_file(const std::filesystem::path& file, const SourceLocation& where, const std::string& what);

}  // namespace limner
