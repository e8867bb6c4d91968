// A look's shade() as a sequence of named stages (issue 10; Look::stage_names):
// each stage a const member function of the look taking the shading point,
// the lights and the partial state the stages before it left, and adding to
// that state and to the result (its layers and AOVs); one that returns false
// has finished the point, and the stages after it do not run.
#pragma once

#include "look/look.h"

#include <span>
#include <string>
#include <vector>

namespace limner {

template <typename LookType, typename State>
struct ShadingStage {
  const char* name;
  bool (LookType::*run)(const ShadingPoint&, std::span<const LightSample>, State&, ShadeResult&) const;
};

// The stages' names, in order.
template <typename LookType, typename State, size_t N>
std::vector<std::string> stage_names_of(const ShadingStage<LookType, State> (&stages)[N]) {
  std::vector<std::string> names;
  for (const ShadingStage<LookType, State>& stage : stages) names.push_back(stage.name);
  return names;
}

// Runs `stages` in order until one finishes the point.
template <typename LookType, typename State, size_t N>
void run_stages(const LookType& look, const ShadingStage<LookType, State> (&stages)[N], const ShadingPoint& point,
                std::span<const LightSample> lights, State& state, ShadeResult& result) {
  for (const ShadingStage<LookType, State>& stage : stages)
    if (!(look.*stage.run)(point, lights, state, result)) return;
}

}  // namespace limner
