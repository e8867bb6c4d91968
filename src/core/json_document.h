// A parsed JSON file that remembers where each value came from, so that any
// error about a value can name its file, line and column (DESIGN.md §5).
// nlohmann-json 3.11 keeps no positions, so a small scanner indexes them.
#pragma once

#include "core/error.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace limner {

using Json = nlohmann::json;
using JsonPointer = nlohmann::json::json_pointer;

class JsonDocument {
 public:
  // Reads and parses a file; malformed JSON throws a BadInput Error at the offending line:col.
  static std::shared_ptr<JsonDocument> parse_file(const std::filesystem::path& file);
  // Parses text; `file_label` is used in locations.
  static std::shared_ptr<JsonDocument> parse_text(const std::string& text, const std::string& file_label,
                                                  const std::filesystem::path& directory = {});
  // A document built in code (the built-in demo, a mesh file framed automatically).
  static std::shared_ptr<JsonDocument> from_json(Json value, const std::string& file_label,
                                                 const std::filesystem::path& directory = {});

  Json& root() { return root_; }
  const Json& root() const { return root_; }
  const std::string& file_label() const { return file_label_; }
  // Folder that relative paths (meshes, brushes, imports) are resolved against.
  const std::filesystem::path& directory() const { return directory_; }

  // Confines every file the scene names (meshes, imports, brush images) to
  // `folder` and below: the preview server must not read outside the scene's
  // folder. Copies of the document keep the confinement.
  void confine_files_to(const std::filesystem::path& folder);
  // A file the scene names, resolved against directory(). When confined, a
  // path that leaves the folder (after "..", symbolic links) is a BadInput
  // error at `where`.
  std::filesystem::path resolve_file(const std::string& path, const SourceLocation& where) const;
  // The folder files are confined to; empty when they are not.
  const std::filesystem::path& confined_folder() const { return confined_to_; }

  // Location of the value at `pointer`; for a value that has no recorded
  // position (added by code or --set) the nearest recorded ancestor's, or the
  // override origin if the value came from --set. `path` is filled in the
  // dotted/indexed form "styles.wc.layers[1].paint".
  SourceLocation locate(const JsonPointer& pointer) const;
  // For text the program printed itself (the preview server's copy of an
  // edited scene): locations then name the file and the key but no line,
  // which would point into text the user never saw.
  void omit_lines_from_locations() { lines_in_locations_ = false; }

  // Records that the value at `pointer` (and below) was set by a --set
  // argument, so errors about it name that argument instead of the file.
  void mark_override(const JsonPointer& pointer, const std::string& origin);

  // Keys of the object at `pointer` in the order the file gives them (nlohmann
  // sorts them); keys added since (by code or --set) follow in sorted order.
  // Empty when there is no object at `pointer`.
  std::vector<std::string> keys_in_file_order(const JsonPointer& pointer) const;

  // "styles.wc.layers[1].paint" for /styles/wc/layers/1/paint.
  static std::string display_path(const JsonPointer& pointer);

 private:
  struct Position {
    int line = 0;
    int column = 0;
  };
  Json root_;
  std::string file_label_;
  std::filesystem::path directory_;
  std::filesystem::path confined_to_;  // empty: not confined
  bool lines_in_locations_ = true;
  std::map<std::string, Position> positions_;   // JSON pointer string → position of the value
  std::map<std::string, std::string> overrides_;  // JSON pointer string → --set origin
  friend class JsonPositionScanner;
};

// "objects.0.transform.rotate" → {"objects", "0", "transform", "rotate"}: the
// dotted paths of --set and animation tracks. Empty parts are kept.
std::vector<std::string> split_dotted_path(const std::string& path);

// Applies one `--set KEY=VALUE` override. KEY is a dotted path (numbers index
// arrays: objects.1.transform.rotate); VALUE is JSON, or a bare string when it
// does not parse as JSON (paint=indian_red). The parent must exist; a missing
// final key may be added to an existing object (the usual unknown-key checks
// then catch typos); an index past an array's end or a path through a
// non-container is an error naming the argument.
void apply_override(JsonDocument& document, const std::string& assignment);

// Levenshtein distance, for "did you mean" suggestions.
int edit_distance(const std::string& a, const std::string& b);
// The candidate closest to `word` if it is close enough to be a likely typo, else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace limner
