// Errors carrying where they come from: a file position and, for scene values,
// the JSON path (e.g. styles.wc.layers[1].paint) or the --set argument.
#pragma once

#include <stdexcept>
#include <string>

namespace limner {

struct SourceLocation {
  std::string file;    // a path, or a pseudo-file such as "--set render.width=abc"
  int line = 0;        // 1-based; 0 = unknown
  int column = 0;      // 1-based; 0 = unknown
  std::string path;    // JSON path of the value, empty if not applicable

  // "file:line:col" with the parts that are known.
  std::string str() const;
};

// The kind decides the exit code the app uses: bad input is 2, a failure while rendering is 1.
enum class ErrorKind { BadInput, RenderFailure };

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, SourceLocation where, std::string message);

  ErrorKind kind() const { return kind_; }
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

  // "file:line:col: error: message (at path)"
  std::string formatted() const;

 private:
  ErrorKind kind_;
  SourceLocation where_;
  std::string message_;
};

// Shorthands for the common case.
[[noreturn]] void throw_input_error(const SourceLocation& where, const std::string& message);
[[noreturn]] void throw_render_error(const std::string& message);

}  // namespace limner
