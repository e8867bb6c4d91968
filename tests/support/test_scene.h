// Helpers for tests that build scenes from JSON text.
#pragma once

#include "core/json_document.h"
#include "scene/scene_loader.h"

#include <string>
#include <vector>

namespace limner::testing {

inline SceneDesc scene_from_json(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_scene_document(JsonDocument::parse_text(text, "test.json"), overrides);
}

}  // namespace limner::testing
