// Walks the raw text of a JSON document that nlohmann-json has already
// accepted and records, for every value, where it starts, so that errors can
// name a line and column (nlohmann-json keeps no positions). Also rejects what
// nlohmann-json lets through silently: a key repeated within one object.
#pragma once

#include "core/error.h"
#include "core/json_document.h"

#include <cstddef>
#include <string>

namespace limner {

class JsonPositionScanner {
 public:
  JsonPositionScanner(const std::string& text, const std::string& file_label);

  // Line and column (1-based, the column counted in UTF-8 characters) of a
  // byte offset; an offset past the end is the position just after the text.
  SourceLocation location_at(std::size_t offset) const;

  // Fills `document`'s positions: an object member is recorded at its key, an
  // array element or the root at its first character. Throws BadInput at a
  // duplicate key, at a number literal equal to `overflowing_number` (the
  // token nlohmann-json reported as out of double range), at nesting deeper
  // than kMaxDepth, or at anything that is not JSON.
  void index(JsonDocument& document, const std::string& overflowing_number = {});

  static constexpr int kMaxDepth = 512;

 private:
  void scan_value(JsonDocument& document, const JsonPointer& pointer, bool record, int depth);
  void scan_object(JsonDocument& document, const JsonPointer& pointer, int depth);
  void scan_array(JsonDocument& document, const JsonPointer& pointer, int depth);
  std::string scan_string();  // returns the decoded string
  void scan_scalar(const JsonPointer& pointer);  // a number or literal
  void skip_whitespace();
  void advance();
  char peek() const { return offset_ < text_.size() ? text_[offset_] : '\0'; }
  bool at_end() const { return offset_ >= text_.size(); }
  [[noreturn]] void fail_here(const std::string& message) const;

  const std::string& text_;
  std::string file_label_;
  std::string overflowing_number_;
  std::size_t offset_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace limner
