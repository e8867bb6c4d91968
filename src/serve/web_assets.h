// The preview page's files, embedded in the binary at build time
// (cmake/embed_files.cmake over src/serve/web), so the server needs no
// install folder and serves nothing from the file system.
#pragma once

#include <span>
#include <string_view>

namespace limner {

struct WebAsset {
  std::string_view path;          // URL path, e.g. "/app.js"
  std::string_view content_type;  // e.g. "application/javascript" (served as UTF-8)
  std::string_view body;
};

std::span<const WebAsset> web_assets();

}  // namespace limner
