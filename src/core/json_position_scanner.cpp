#include "core/json_position_scanner.h"

#include <map>

namespace limner {

namespace {

bool is_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

bool is_json_whitespace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool ends_scalar(char c) { return is_json_whitespace(c) || c == ',' || c == ']' || c == '}' || c == ':'; }

}  // namespace

JsonPositionScanner::JsonPositionScanner(const std::string& text, const std::string& file_label)
    : text_(text), file_label_(file_label) {}

SourceLocation JsonPositionScanner::location_at(std::size_t offset) const {
  if (offset > text_.size()) offset = text_.size();
  SourceLocation where;
  where.file = file_label_;
  where.line = 1;
  where.column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text_[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else if (!is_continuation_byte(text_[i])) {
      ++where.column;
    }
  }
  return where;
}

void JsonPositionScanner::index(JsonDocument& document, const std::string& overflowing_number) {
  overflowing_number_ = overflowing_number;
  offset_ = 0;
  line_ = 1;
  column_ = 1;
  // nlohmann-json skips a UTF-8 byte order mark; it takes no column.
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) offset_ = 3;
  skip_whitespace();
  scan_value(document, JsonPointer(), true, 0);
  skip_whitespace();
  if (!at_end()) fail_here("malformed JSON: unexpected text after the document");
}

void JsonPositionScanner::advance() {
  const char c = text_[offset_++];
  if (c == '\n') {
    ++line_;
    column_ = 1;
  } else if (!is_continuation_byte(c)) {
    ++column_;
  }
}

void JsonPositionScanner::skip_whitespace() {
  while (!at_end() && is_json_whitespace(peek())) advance();
}

void JsonPositionScanner::fail_here(const std::string& message) const {
  SourceLocation where;
  where.file = file_label_;
  where.line = line_;
  where.column = column_;
  throw_input_error(where, message);
}

void JsonPositionScanner::scan_value(JsonDocument& document, const JsonPointer& pointer, bool record,
                                     int depth) {
  if (depth > kMaxDepth) fail_here("JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
  if (record) document.positions_[pointer.to_string()] = {line_, column_};
  switch (peek()) {
    case '{': scan_object(document, pointer, depth + 1); break;
    case '[': scan_array(document, pointer, depth + 1); break;
    case '"': scan_string(); break;
    default: scan_scalar(pointer); break;
  }
}

void JsonPositionScanner::scan_object(JsonDocument& document, const JsonPointer& pointer, int depth) {
  advance();  // '{'
  std::map<std::string, JsonDocument::Position> seen;
  skip_whitespace();
  if (peek() == '}') {
    advance();
    return;
  }
  while (true) {
    skip_whitespace();
    if (peek() != '"') fail_here("malformed JSON: expected a key");
    const JsonDocument::Position key_position{line_, column_};
    const std::string key = scan_string();
    const JsonPointer member = pointer / key;
    const auto [first, inserted] = seen.emplace(key, key_position);
    if (!inserted) {
      SourceLocation where{file_label_, key_position.line, key_position.column,
                           JsonDocument::display_path(member)};
      throw_input_error(where, "duplicate key '" + key + "' (first at line " +
                                   std::to_string(first->second.line) + ", column " +
                                   std::to_string(first->second.column) +
                                   "); the later value would silently replace the earlier");
    }
    document.positions_[member.to_string()] = key_position;
    skip_whitespace();
    if (peek() != ':') fail_here("malformed JSON: expected ':'");
    advance();
    skip_whitespace();
    scan_value(document, member, false, depth);
    skip_whitespace();
    if (peek() == ',') {
      advance();
      continue;
    }
    if (peek() == '}') {
      advance();
      return;
    }
    fail_here("malformed JSON: expected ',' or '}'");
  }
}

void JsonPositionScanner::scan_array(JsonDocument& document, const JsonPointer& pointer, int depth) {
  advance();  // '['
  skip_whitespace();
  if (peek() == ']') {
    advance();
    return;
  }
  for (std::size_t index = 0;; ++index) {
    skip_whitespace();
    scan_value(document, pointer / index, true, depth);
    skip_whitespace();
    if (peek() == ',') {
      advance();
      continue;
    }
    if (peek() == ']') {
      advance();
      return;
    }
    fail_here("malformed JSON: expected ',' or ']'");
  }
}

std::string JsonPositionScanner::scan_string() {
  const std::size_t start = offset_;
  advance();  // opening quote
  bool escaped = false;
  while (true) {
    if (at_end()) fail_here("malformed JSON: missing closing quote");
    const char c = peek();
    if (c == '\\') {
      escaped = true;
      advance();
      if (at_end()) fail_here("malformed JSON: missing closing quote");
    } else if (c == '"') {
      advance();
      break;
    }
    advance();
  }
  if (!escaped) return text_.substr(start + 1, offset_ - start - 2);
  // Escapes (\u00e9, \") are decoded by nlohmann-json, which accepted this text already.
  return Json::parse(text_.begin() + static_cast<std::ptrdiff_t>(start),
                     text_.begin() + static_cast<std::ptrdiff_t>(offset_))
      .get<std::string>();
}

void JsonPositionScanner::scan_scalar(const JsonPointer& pointer) {
  const std::size_t start = offset_;
  const int line = line_;
  const int column = column_;
  while (!at_end() && !ends_scalar(peek())) advance();
  if (offset_ == start) fail_here("malformed JSON: expected a value");
  if (!overflowing_number_.empty() && text_.compare(start, offset_ - start, overflowing_number_) == 0) {
    const SourceLocation where{file_label_, line, column, JsonDocument::display_path(pointer)};
    throw_input_error(where, "number " + overflowing_number_ + " is out of range for a double");
  }
}

}  // namespace limner
