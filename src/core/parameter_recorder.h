// Recording what a reader reads: while a ScopedParameterRecording is alive on
// a thread, every Parameters getter called on that thread notes the key's
// JSON pointer, its type, the fallback it would use, its limits and choices.
// The preview server builds its parameter panels from this (serve/
// parameter_schema.h), so the panels list exactly the keys the renderer reads
// with the defaults it really uses, and cannot drift from a hand-kept list.
// With no recording active a getter pays one thread_local load.
#pragma once

#include "core/json_document.h"
#include "core/parameter_table.h"  // json_number

#include <optional>
#include <string>
#include <vector>

namespace limner {

class Parameters;

struct RecordedParameter {
  const JsonDocument* document = nullptr;  // the document read (paints resolve through temporary ones)
  JsonPointer pointer;                     // of the key
  // "number", "integer", "boolean", "string", "choice", "vec3", "vec2",
  // "color", "json" (raw value), "object" (an optional nested object),
  // "array" (an array of objects), "key" (known to the reader but not read: accept()).
  std::string type;
  Json fallback;                        // what is used when the key is absent; null when there is none
  std::optional<double> min, max;       // hard limits, when the reader has them
  std::vector<std::string> choices;     // for "choice"
  bool present = false;                 // whether the key is in the document read
};

class ParameterRecorder;

namespace detail {
// constinit: no dynamic initialisation, so reading it is a plain TLS load
// (no call to a thread_local init wrapper) in every translation unit.
extern constinit thread_local ParameterRecorder* active_parameter_recorder;
}  // namespace detail

class ParameterRecorder {
 public:
  // The recorder of the current thread's innermost recording, or nullptr.
  static ParameterRecorder* active() { return detail::active_parameter_recorder; }

  void record(RecordedParameter parameter) { parameters_.push_back(std::move(parameter)); }
  // In the order read; a key read twice appears twice.
  const std::vector<RecordedParameter>& parameters() const { return parameters_; }

 private:
  std::vector<RecordedParameter> parameters_;
};

// Makes `recorder` the current thread's active recorder until destroyed;
// recordings nest (the previous one is active again afterwards).
class ScopedParameterRecording {
 public:
  explicit ScopedParameterRecording(ParameterRecorder& recorder);
  ~ScopedParameterRecording();
  ScopedParameterRecording(const ScopedParameterRecording&) = delete;
  ScopedParameterRecording& operator=(const ScopedParameterRecording&) = delete;

 private:
  ParameterRecorder* previous_;
};

// For a key a reader handles by hand (has() and get_json(), with a default
// the getters never see): records it as `type` with `fallback`. Nothing
// happens without an active recording.
// The getters record through it too.
void record_parameter(const Parameters& owner, const std::string& key, const std::string& type, Json fallback,
                      std::optional<double> min = std::nullopt, std::optional<double> max = std::nullopt,
                      const std::vector<std::string>& choices = {});

}  // namespace limner
