#include "core/parameter_recorder.h"

#include "core/parameters.h"

#include <array>
#include <charconv>
#include <cmath>

namespace limner {

constinit thread_local ParameterRecorder* detail::active_parameter_recorder = nullptr;

ScopedParameterRecording::ScopedParameterRecording(ParameterRecorder& recorder)
    : previous_(detail::active_parameter_recorder) {
  detail::active_parameter_recorder = &recorder;
}

ScopedParameterRecording::~ScopedParameterRecording() { detail::active_parameter_recorder = previous_; }

void record_parameter(const Parameters& owner, const std::string& key, const std::string& type, Json fallback,
                      std::optional<double> min, std::optional<double> max, const std::vector<std::string>& choices) {
  ParameterRecorder* recorder = ParameterRecorder::active();
  if (!recorder || !owner.document()) return;
  RecordedParameter parameter;
  parameter.document = owner.document().get();
  parameter.pointer = owner.pointer() / key;
  parameter.type = type;
  parameter.fallback = std::move(fallback);
  if (min && std::isfinite(*min)) parameter.min = min;
  if (max && std::isfinite(*max)) parameter.max = max;
  parameter.choices = choices;
  parameter.present = owner.has(key);
  recorder->record(std::move(parameter));
}


}  // namespace limner
