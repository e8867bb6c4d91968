#include "look/aov_slots.h"

#include "core/check.h"

#include <algorithm>

namespace limner {

int AovChannel::components() const {
  switch (kind) {
    case Kind::Scalar: return 1;
    case Kind::UV: return 2;
    case Kind::Vector:
    case Kind::Color: return 3;
  }
  return 1;
}

std::vector<std::string> AovChannel::channel_names() const {
  switch (kind) {
    case Kind::Scalar: return {name};
    case Kind::UV: return {name + ".U", name + ".V"};
    case Kind::Vector: return {name + ".X", name + ".Y", name + ".Z"};
    case Kind::Color: return {name + ".R", name + ".G", name + ".B"};
  }
  return {name};
}

AovSlot AovLayout::slot(const std::string& name) const {
  for (size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i].name == name) return {int(i), channels_[i].components()};
  std::string declared;
  for (const AovChannel& channel : channels_) declared += (declared.empty() ? "" : ", ") + channel.name;
  LIMNER_CHECK(false, "no AOV '" + name + "' among the look's declared AOVs (" +
                          (declared.empty() ? std::string("none") : declared) + ")");
  return {};
}

bool AovLayout::has(const std::string& name) const {
  return std::any_of(channels_.begin(), channels_.end(), [&](const AovChannel& c) { return c.name == name; });
}

AovRequest AovRequest::every(const AovLayout& layout) {
  AovRequest request(layout);
  for (const AovChannel& channel : layout.channels()) request.ask(layout.slot(channel.name));
  return request;
}

int AovRequest::ask(AovSlot slot) {
  LIMNER_CHECK(slot.index >= 0 && size_t(slot.index) < offsets_.size(),
               "AOV slot " + std::to_string(slot.index) + " is not one of the look's " +
                   std::to_string(offsets_.size()));
  int& offset = offsets_[size_t(slot.index)];
  if (offset < 0) {
    offset = size_;
    size_ += slot.components;
  }
  return offset;
}

}  // namespace limner
