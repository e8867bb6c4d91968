#include "core/prepared_parameters.h"

namespace limner {

namespace {

void add_json(ContentHasher& hasher, const Json& value) {
  hasher.add(uint64_t(value.is_number() ? Json::value_t::number_float : value.type()));
  if (value.is_number()) {
    hasher.add(value.get<double>());
  } else if (value.is_object()) {
    hasher.add(uint64_t(value.size()));
    for (const auto& [key, item] : value.items()) {
      hasher.add(std::string_view(key));
      add_json(hasher, item);
    }
  } else if (value.is_array()) {
    hasher.add(uint64_t(value.size()));
    for (const Json& item : value) add_json(hasher, item);
  } else {
    hasher.add(std::string_view(value.dump()));
  }
}

}  // namespace

void add_prepared_parameters(ContentHasher& hasher, const ParameterTable& table, const Json& object) {
  for (const ParameterSpec& spec : table.specs()) {
    if (!spec.prepares) continue;
    hasher.add(std::string_view(spec.key));
    const bool present = object.is_object() && object.contains(spec.key);
    add_json(hasher, present ? object.at(spec.key) : spec.fallback);
  }
}

}  // namespace limner
