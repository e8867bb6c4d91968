// limner.Scene: a scene document (a file, a dict in the scene format, or the
// built-in demo) and the edits made to it, each checked as `--set` checks it.
#pragma once

#include "core/json_document.h"
#include "core/preparation_cache.h"
#include "render/shot.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

namespace limner::python {

class Scene {
 public:
  explicit Scene(std::shared_ptr<const JsonDocument> base);

  // Edits, KEY=VALUE exactly as --set takes them (the scene's so far and a
  // new one), checked: the scene is loaded with them and its looks are built
  // (the checks `limner render` makes before rendering); an error is thrown
  // as BadInput. It reads only the unchanging document, so it runs without the GIL.
  struct CheckedEdit {
    std::vector<std::string> overrides;
    std::shared_ptr<JsonDocument> loaded;
  };
  CheckedEdit check_edits(std::vector<std::string> overrides) const;
  // Keeps a checked edit (with the GIL held, as every change of the scene).
  void apply(CheckedEdit edit);
  // The value at a dotted path (objects.0.transform.rotate) as JSON, as the
  // scene's first frame reads it (the edits applied); BadInput for a path that does not exist.
  Json get(const std::string& key) const;

  // The parameter schema of the edited scene (serve/parameter_schema.h), its
  // watercolor styles' built-in layers written out so that they are listed.
  Json schema() const;

  const std::vector<std::string>& overrides() const { return overrides_; }
  // What its checks and renders prepared, kept for the next (a copy shares it):
  // Scene.cache_stats() reads its statistics.
  PreparationCache& cache() const { return *cache_; }

  // The shot the edited scene renders (its animation read, BadInput if bad).
  Shot shot() const { return Shot(base_, overrides_, cache_.get()); }

 private:
  // Loads and builds the scene with `overrides`, throwing its first error; returns the loaded document.
  std::shared_ptr<JsonDocument> check(const std::vector<std::string>& overrides) const;

  std::shared_ptr<const JsonDocument> base_;
  std::vector<std::string> overrides_;
  std::shared_ptr<JsonDocument> loaded_;  // the first frame's document, edits applied
  std::shared_ptr<PreparationCache> cache_ = std::make_shared<PreparationCache>();  // thread-safe
};

// limner.Scene in `module`.
void bind_scene(pybind11::module_& module);

}  // namespace limner::python
