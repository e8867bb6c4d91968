// AOVs by name (issue 10): a look declares its AOVs once (Look::aov_channels),
// takes a slot for each by name when it is made (AovLayout::slot), and its
// shade() writes through the slot (ShadeResult::write) instead of at an offset
// of its own. Per render the renderer asks each look only for the AOVs the
// film carries (AovRequest): a slot nobody asked for is not stored, and a
// look may skip computing it (ShadeResult::wants).
#pragma once

#include "core/color.h"
#include "core/math.h"

#include <string>
#include <vector>

namespace limner {

// An AOV a look can write. A scalar is channel `name`; a vector has
// components name.X/.Y/.Z; a colour name.R/.G/.B; a 2-vector name.U/.V.
struct AovChannel {
  enum class Kind { Scalar, Vector, Color, UV };
  std::string name;
  Kind kind = Kind::Scalar;

  int components() const;
  std::vector<std::string> channel_names() const;
};

// One of a look's AOVs, as its layout named it.
struct AovSlot {
  int index = -1;      // into the look's aov_channels(); −1: none
  int components = 0;  // its floats
};

// A look's declared AOVs, by name.
class AovLayout {
 public:
  AovLayout() = default;
  explicit AovLayout(std::vector<AovChannel> channels) : channels_(std::move(channels)) {}

  // The slot of the AOV `name`. A name the look did not declare is a bug in
  // the look, not the user's input (the user's names are checked against
  // aov_channels() with a location: check_aov_names): LIMNER_CHECK.
  AovSlot slot(const std::string& name) const;
  bool has(const std::string& name) const;
  const std::vector<AovChannel>& channels() const { return channels_; }

 private:
  std::vector<AovChannel> channels_;
};

// The AOVs one render wants of one look: where each wanted slot's floats go
// in ShadeResult::aov_values, the others nowhere.
class AovRequest {
 public:
  explicit AovRequest(const AovLayout& layout) : offsets_(layout.channels().size(), -1) {}
  // Every slot of `layout`, in its order (each channel's components consecutive).
  static AovRequest every(const AovLayout& layout);

  // Asks for `slot` (again: the same floats); returns its first float's offset.
  int ask(AovSlot slot);
  // Its offset, or −1 when not asked.
  int offset(AovSlot slot) const {
    return slot.index >= 0 && size_t(slot.index) < offsets_.size() ? offsets_[size_t(slot.index)] : -1;
  }
  // The floats of every slot asked.
  int size() const { return size_; }

 private:
  std::vector<int> offsets_;  // per slot of the layout
  int size_ = 0;
};

}  // namespace limner
