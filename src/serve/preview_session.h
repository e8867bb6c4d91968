// The state behind `limner serve`: the scene being tuned, a generation per
// accepted edit, progressive preview renders that a newer edit cancels, and
// Save. An edit reloads the scene exactly as `limner render` loads a file, so
// every check (unknown keys, ranges) applies; view-independent preparation is
// reused through the session's PreparationCache (subdivided meshes, BVHs,
// watercolor surfaces and LIC textures, media noise, brushes), keyed by
// content and by the parameters declared prepared(), so only an edit of such
// a parameter prepares again. The first (smallest) preview
// level is subdivided for its own size (render.dicing_rate), so such an edit
// shows its first image soon; the others as `limner render` subdivides.
#pragma once

#include "core/json_document.h"
#include "core/preparation_cache.h"
#include "serve/preview_levels.h"

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <list>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace limner {

struct PreviewSessionOptions {
  int max_preview_size = 640;  // long side of the full preview level, in pixels
  int threads = 0;             // render threads; 0 = all cores
  // Files the scene names may be read from this folder and below (serve
  // --root); empty: the scene's own folder. Save writes into the scene's folder either way.
  std::filesystem::path read_root;
};

// Where the scene came from and where Save may write.
struct PreviewSource {
  std::string document_text;     // the scene JSON, keys in the order to keep
  std::string file_text;         // the file's own text when document_text rewrites it (errors point into it)
  std::string label;             // "teapot.json" or "builtin:demo", for errors and the page
  std::filesystem::path folder;  // every file read or written must be inside it
  std::string save_name;         // the name Save offers, relative to folder
};

// The scene file (JSON, glTF or mesh file), or the built-in demo with the current folder as its folder.
PreviewSource preview_source_for_file(const std::filesystem::path& file);
PreviewSource preview_source_for_demo(const std::filesystem::path& folder);

struct PreviewImage {
  std::string png;
  uint64_t generation = 0;
  int level = 0;
  double milliseconds = 0.0;  // render and encoding, 0 when it came from the cache
};

// A request for a generation that is no longer current, or whose render a newer edit cancelled.
struct StalePreview : std::runtime_error {
  StalePreview() : std::runtime_error("stale: a newer edit or preview request replaced this one") {}
};

// Save refused: the path leaves the folder or is not a .json file (Forbidden), or exists (Exists).
struct SaveRefused : std::runtime_error {
  enum class Reason { Forbidden, Exists };
  SaveRefused(Reason reason, const std::string& message) : std::runtime_error(message), reason(reason) {}
  Reason reason;
};

struct SaveResult {
  std::string path;    // relative to the folder
  std::string backup;  // relative to the folder; empty when nothing was overwritten
  uintmax_t bytes = 0;
};

class PreviewSession {
 public:
  // Loads the source's scene; throws a BadInput limner::Error if it is invalid.
  PreviewSession(PreviewSource source, PreviewSessionOptions options = {});
  ~PreviewSession();
  PreviewSession(const PreviewSession&) = delete;
  PreviewSession& operator=(const PreviewSession&) = delete;

  // Replaces the scene by `document` (an object) if it loads; returns the new
  // description. On error throws limner::Error and the current scene stays.
  // A render still running for the old generation stops at its next tile.
  // Edits take effect in the order they arrived: one that finishes loading
  // after a newer edit took effect is dropped (throws StalePreview).
  nlohmann::ordered_json update(const nlohmann::ordered_json& document);

  // What the page needs: generation, document, camera, levels, views, schema, paints (see docs/serve.md).
  nlohmann::ordered_json describe() const;
  uint64_t generation() const { return generation_.load(); }

  // Level `level` of `generation`, as `view` ("color", "layer:K" or "aov:NAME").
  // Throws StalePreview when the generation is an older one, or when a newer
  // edit or a newer render request stopped it (the page asks one at a time);
  // BadInput for a generation, level or view that does not exist.
  PreviewImage render(uint64_t generation, int level, const std::string& view);

  // Writes the current document to `path`: a .json file name in the scene's
  // folder (not a sub-folder, so the scene's relative paths stay right).
  SaveResult save(const std::string& path, bool overwrite);

  const std::filesystem::path& folder() const { return folder_; }

  // What the session has prepared, kept between edits (its statistics: GET /api/stats).
  PreparationCache& preparation_cache() const { return preparation_; }

  // Shutting down: every render running or asked for from now on stops as stale.
  void stop_renders() { stopped_ = true; }

 private:
  struct Snapshot;
  // The scene loaded from `text` as `limner render` loads it, without levels,
  // views or description. `label` names the text in error locations;
  // `printed` text is the server's own (an edit), so its locations give no lines.
  std::shared_ptr<Snapshot> load_snapshot(const std::string& text, const std::string& label, bool printed) const;
  // A loaded scene with everything the page is told about it.
  std::shared_ptr<Snapshot> make_snapshot(const std::string& text, const std::string& label, uint64_t generation,
                                          bool printed = false) const;
  nlohmann::ordered_json describe_snapshot(const Snapshot& snapshot, nlohmann::ordered_json document,
                                           nlohmann::ordered_json views) const;
  std::shared_ptr<const Snapshot> current() const;

  std::string label_;
  std::filesystem::path folder_;     // the scene's: Save writes here
  std::filesystem::path read_root_;  // files the scene names must be inside it
  std::string save_name_;
  PreviewSessionOptions options_;
  mutable PreparationCache preparation_;  // thread-safe; filled by const loads

  mutable std::mutex state_mutex_;  // guards snapshot_ and cache_
  std::shared_ptr<const Snapshot> snapshot_;
  std::atomic<uint64_t> generation_{0};
  std::atomic<bool> stopped_{false};
  std::atomic<uint64_t> requests_{0};  // preview renders asked for; the newest wins
  std::atomic<uint64_t> edits_{0};     // updates asked for, numbered in arrival order
  uint64_t newest_edit_applied_ = 0;   // guarded by state_mutex_
  std::mutex render_mutex_;  // one render at a time: it already uses every core
  std::mutex save_mutex_;
  struct CachedImage {
    uint64_t generation;
    int level;
    std::string view;
    std::string png;
  };
  std::list<CachedImage> cache_;  // most recent first, current generation only
};

}  // namespace limner
