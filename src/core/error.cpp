#include "core/error.h"

namespace limner {

std::string SourceLocation::str() const {
  std::string text = file.empty() ? std::string("limner") : file;
  if (line > 0) {
    text += ":" + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
  }
  return text;
}

static std::string compose(const SourceLocation& where, const std::string& message) {
  std::string text = where.str() + ": error: " + message;
  if (!where.path.empty()) text += " (at " + where.path + ")";
  return text;
}

Error::Error(ErrorKind kind, SourceLocation where, std::string message)
    : std::runtime_error(compose(where, message)),
      kind_(kind),
      where_(std::move(where)),
      message_(std::move(message)) {}

std::string Error::formatted() const { return what(); }

void throw_input_error(const SourceLocation& where, const std::string& message) {
  throw Error(ErrorKind::BadInput, where, message);
}

void throw_render_error(const std::string& message) {
  throw Error(ErrorKind::RenderFailure, SourceLocation{}, message);
}

}  // namespace limner
