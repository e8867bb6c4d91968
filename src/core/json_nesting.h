// How deep JSON text nests, read without parsing it: recursive readers
// (tinygltf's JSON-to-Value conversion, copying and printing JSON) use one
// stack frame per level, so a text nested deeper than they can follow is
// refused before it reaches them (a 40 KB glTF nesting `extras` 20,000 deep
// overflowed the stack).
#pragma once

#include <string_view>

namespace limner {

// The deepest nesting of arrays and objects in `text`, brackets inside strings skipped.
int json_nesting_depth(std::string_view text);

}  // namespace limner
