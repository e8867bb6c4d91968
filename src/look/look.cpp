#include "look/look.h"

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

}  // namespace limner
