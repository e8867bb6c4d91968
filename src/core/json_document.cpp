#include "core/json_document.h"

#include "core/file_confinement.h"
#include "core/json_position_scanner.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <tuple>

namespace limner {

namespace {

bool is_literal_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '+' ||
         c == '-' || c == '.';
}

bool is_index(const std::string& token) {
  return !token.empty() && std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 4:
// syntax error while parsing value - unexpected '}'; expected end of input"
// becomes "malformed JSON: unexpected '}'; expected end of input". Its
// "last read" excerpt is dropped: it is often not the offending token.
std::string readable_parse_message(const std::string& what) {
  std::string text = what;
  const std::size_t head = text.find("parse error");
  if (head != std::string::npos) {
    const std::size_t colon = text.find(": ", head);
    if (colon != std::string::npos) text.erase(0, colon + 2);
  }
  const std::string syntax = "syntax error while parsing ";
  if (text.compare(0, syntax.size(), syntax) == 0) {
    const std::size_t dash = text.find(" - ");
    if (dash != std::string::npos) text.erase(0, dash + 3);
  }
  const std::size_t last_read = text.find("; last read: ");
  if (last_read != std::string::npos) {
    const std::size_t expected = text.rfind("; expected ");
    if (expected != std::string::npos && expected > last_read)
      text.erase(last_read, expected - last_read);
    else
      text.erase(last_read);
  }
  return "malformed JSON: " + text;
}

// The token nlohmann names in "number overflow parsing '1e500'".
std::string overflowing_token(const std::string& what) {
  const std::string marker = "number overflow parsing '";
  const std::size_t start = what.find(marker);
  const std::size_t end = what.rfind('\'');
  if (start == std::string::npos || end == std::string::npos || end < start + marker.size()) return {};
  return what.substr(start + marker.size(), end - start - marker.size());
}

bool is_blank(const std::string& text) {
  std::size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  return text.find_first_not_of(" \t\r\n", start) == std::string::npos;
}

}  // namespace

std::shared_ptr<JsonDocument> JsonDocument::parse_file(const std::filesystem::path& file) {
  const SourceLocation where{file.string(), 0, 0, ""};
  std::error_code status_error;
  if (std::filesystem::is_directory(file, status_error))
    throw_input_error(where, "cannot read the file: it is a directory");
  // A FIFO or a device would block the read below, or never end it.
  if (std::filesystem::exists(file, status_error) && !std::filesystem::is_regular_file(file, status_error))
    throw_input_error(where, "cannot read the file: it is not a regular file (a FIFO, a socket or a device)");
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    const int open_error = errno;
    if (!std::filesystem::exists(file, status_error)) throw_input_error(where, "no such file");
    throw_input_error(where, std::string("cannot open the file: ") + std::strerror(open_error));
  }
  std::ostringstream contents;
  contents << stream.rdbuf();
  if (stream.bad()) throw_input_error(where, "cannot read the file");
  return parse_text(contents.str(), file.string(), file.parent_path());
}

std::shared_ptr<JsonDocument> JsonDocument::parse_text(const std::string& text, const std::string& file_label,
                                                       const std::filesystem::path& directory) {
  auto document = std::make_shared<JsonDocument>();
  document->file_label_ = file_label;
  document->directory_ = directory;
  JsonPositionScanner scanner(text, file_label);
  if (is_blank(text)) throw_input_error(scanner.location_at(0), "malformed JSON: the document is empty");
  std::string overflowing_number;
  try {
    document->root_ = Json::parse(text);
  } catch (const Json::parse_error& error) {
    // `byte` counts from 1 and names the character that could not be read.
    std::size_t offset = error.byte > 0 ? error.byte - 1 : 0;
    const std::string message = readable_parse_message(error.what());
    // A bad literal or number is reported where it starts, not where reading stopped.
    if (message.find("invalid literal") != std::string::npos ||
        message.find("invalid number") != std::string::npos) {
      offset = std::min(offset, text.size());
      while (offset > 0 && is_literal_character(text[offset - 1])) --offset;
    }
    throw_input_error(scanner.location_at(offset), message);
  } catch (const Json::out_of_range& error) {
    overflowing_number = overflowing_token(error.what());
    if (overflowing_number.empty()) throw_input_error(scanner.location_at(0), error.what());
  }
  scanner.index(*document, overflowing_number);
  // Not reached when nlohmann reported an overflow: the scanner throws at that number.
  if (!overflowing_number.empty())
    throw_input_error(scanner.location_at(0), "number " + overflowing_number + " is out of range");
  return document;
}

std::shared_ptr<JsonDocument> JsonDocument::from_json(Json value, const std::string& file_label,
                                                      const std::filesystem::path& directory) {
  auto document = std::make_shared<JsonDocument>();
  document->root_ = std::move(value);
  document->file_label_ = file_label;
  document->directory_ = directory;
  return document;
}

SourceLocation JsonDocument::locate(const JsonPointer& pointer) const {
  SourceLocation where{file_label_, 0, 0, display_path(pointer)};
  JsonPointer level = pointer;
  while (true) {
    const std::string key = level.to_string();
    // An override wins over a position: mark_override drops the positions
    // below it, and its own position only keeps the member's place in order.
    if (const auto override_origin = overrides_.find(key); override_origin != overrides_.end()) {
      where.file = override_origin->second;
      return where;
    }
    if (const auto position = positions_.find(key); position != positions_.end()) {
      if (lines_in_locations_) {
        where.line = position->second.line;
        where.column = position->second.column;
      }
      return where;
    }
    if (level.empty()) return where;
    level = level.parent_pointer();
  }
}

void JsonDocument::confine_files_to(const std::filesystem::path& folder) { confined_to_ = canonical_path(folder); }

std::filesystem::path JsonDocument::resolve_file(const std::string& path, const SourceLocation& where) const {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(path).is_absolute() ? fs::path(path) : directory_ / path;
  if (confined_to_.empty()) return file;
  if (!path_inside_folder(file, confined_to_))
    throw_input_error(where, "'" + path + "' is outside " + confined_to_.string() +
                                 ", the folder the preview server may read (limner serve --root widens it)");
  return file;
}

void JsonDocument::mark_override(const JsonPointer& pointer, const std::string& origin) {
  const std::string key = pointer.to_string();
  // Whatever was recorded below the replaced value describes text that is gone.
  const std::string below = key + "/";
  auto erase_below = [&below](auto& recorded) {
    for (auto entry = recorded.lower_bound(below);
         entry != recorded.end() && entry->first.compare(0, below.size(), below) == 0;)
      entry = recorded.erase(entry);
  };
  erase_below(positions_);
  erase_below(overrides_);
  overrides_[key] = origin;
}

std::vector<std::string> JsonDocument::keys_in_file_order(const JsonPointer& pointer) const {
  if (!root_.contains(pointer)) return {};
  const Json& object = root_.at(pointer);
  if (!object.is_object()) return {};
  struct Member {
    std::string key;
    bool recorded;
    Position position;
  };
  std::vector<Member> members;
  members.reserve(object.size());
  for (const auto& item : object.items()) {
    const auto position = positions_.find((pointer / item.key()).to_string());
    if (position != positions_.end())
      members.push_back({item.key(), true, position->second});
    else
      members.push_back({item.key(), false, {}});
  }
  std::stable_sort(members.begin(), members.end(), [](const Member& a, const Member& b) {
    if (a.recorded != b.recorded) return a.recorded;
    if (!a.recorded) return false;  // keep nlohmann's sorted order
    return std::tie(a.position.line, a.position.column) < std::tie(b.position.line, b.position.column);
  });
  std::vector<std::string> keys;
  keys.reserve(members.size());
  for (auto& member : members) keys.push_back(std::move(member.key));
  return keys;
}

std::string JsonDocument::display_path(const JsonPointer& pointer) {
  std::vector<std::string> tokens;
  for (JsonPointer level = pointer; !level.empty(); level.pop_back()) tokens.push_back(level.back());
  std::string path;
  for (auto token = tokens.rbegin(); token != tokens.rend(); ++token) {
    if (is_index(*token)) {
      path += "[" + *token + "]";
    } else {
      if (!path.empty()) path += ".";
      path += *token;
    }
  }
  return path;
}

std::vector<std::string> split_dotted_path(const std::string& path) {
  std::vector<std::string> segments;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    segments.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return segments;
    start = dot + 1;
  }
}

void apply_override(JsonDocument& document, const std::string& assignment) {
  const std::string origin = "--set " + assignment;
  const SourceLocation where{origin, 0, 0, ""};
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos) throw_input_error(where, "expected KEY=VALUE, e.g. render.width=1280");
  std::string key = assignment.substr(0, equals);
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  if (key.empty()) throw_input_error(where, "the key before '=' is empty");
  const std::vector<std::string> segments = split_dotted_path(key);
  if (std::find(segments.begin(), segments.end(), "") != segments.end())
    throw_input_error(where, "the key '" + key + "' has an empty part");

  const std::string value_text = assignment.substr(equals + 1);
  Json value;
  try {
    value = Json::parse(value_text);
  } catch (const Json::exception&) {
    value = value_text;  // paint=indian_red
  }

  Json* node = &document.root();
  JsonPointer pointer;
  std::string walked;  // the dotted key so far, for messages
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& segment = segments[i];
    const bool last = i + 1 == segments.size();
    const std::string here = walked.empty() ? segment : walked + "." + segment;
    const std::string container = walked.empty() ? std::string("the document") : "'" + walked + "'";
    if (node->is_object()) {
      if (!last && !node->contains(segment)) {
        std::vector<std::string> keys;
        for (const auto& item : node->items()) keys.push_back(item.key());
        const std::string suggestion = closest_match(segment, keys);
        std::string message = "unknown path '" + here + "'";
        if (!suggestion.empty())
          message += " — did you mean '" + (walked.empty() ? suggestion : walked + "." + suggestion) + "'?";
        else
          message += " (to add it, give it whole: " + here + "={...})";
        throw_input_error(where, message);
      }
      pointer = pointer / segment;
      node = &(*node)[segment];
    } else if (node->is_array()) {
      std::size_t index = 0;
      const auto parsed = std::from_chars(segment.data(), segment.data() + segment.size(), index);
      if (!is_index(segment) || parsed.ec != std::errc())
        throw_input_error(where, container + " is an array; '" + segment + "' is not an index");
      if (index >= node->size())
        throw_input_error(where, "index " + segment + " is out of range for " + container + " (" +
                                     std::to_string(node->size()) +
                                     (node->size() == 1 ? " element)" : " elements)"));
      pointer = pointer / index;
      node = &(*node)[index];
    } else {
      throw_input_error(where, container + " is a " + std::string(node->type_name()) +
                                   ", not an object or array, so it has no '" + segment + "'");
    }
    walked = here;
  }
  *node = std::move(value);
  document.mark_override(pointer, origin);
}

int edit_distance(const std::string& a, const std::string& b) {
  // Two rows of the Wagner–Fischer table.
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  // Tolerated typos: one edit for words of up to 3 letters, two (a swapped
  // pair counts two) up to 7, three beyond; and never a candidate that shares
  // nothing with the word ("x" is not a typo of "y").
  const int tolerance = word.size() <= 3 ? 1 : word.size() <= 7 ? 2 : 3;
  std::string best;
  int best_distance = tolerance + 1;
  for (const std::string& candidate : candidates) {
    const int distance = edit_distance(word, candidate);
    const int longer = static_cast<int>(std::max(word.size(), candidate.size()));
    if (distance < best_distance && distance < longer) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace limner
