#include "core/check.h"

#include <filesystem>

namespace limner {

namespace {

// The path below src/, so the message reads the same from any build folder.
std::string source_path(const char* file) {
  const std::string path = file;
  const size_t src = path.rfind("src/");
  return src == std::string::npos ? std::filesystem::path(path).filename().string() : path.substr(src);
}

}  // namespace

InvariantViolation::InvariantViolation(const char* file, int line, const char* condition, const std::string& message)
    : std::logic_error(source_path(file) + ":" + std::to_string(line) + ": check failed: " + condition +
                       (message.empty() ? std::string() : ": " + message)),
      file_(source_path(file)),
      line_(line) {}

void fail_check(const char* file, int line, const char* condition, const std::string& message) {
  throw InvariantViolation(file, line, condition, message);
}

}  // namespace limner
