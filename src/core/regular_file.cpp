#include "core/regular_file.h"

namespace limner {

void require_regular_file(const std::filesystem::path& file, const SourceLocation& where, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  auto refuse = [&](const std::string& reason) {
    throw_input_error(where, "cannot read " + what + " '" + file.string() + "': " + reason);
  };
  if (!fs::exists(status)) refuse("no such file");
  if (fs::is_directory(status)) refuse("it is a folder");
  if (!fs::is_regular_file(status))
    refuse(std::string("it is not a regular file (") +
           (fs::is_fifo(status) ? "a FIFO" : fs::is_socket(status) ? "a socket" : "a device") + ")");
}

}  // namespace limner
