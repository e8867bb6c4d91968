// The part of a preparation cache key (core/preparation_cache.h) that comes
// from parameters: the values of the keys whose table declaration says
// prepared(), read from the table, so a key declared prepared() keys the
// cache without anyone writing it into a key struct, and a change of any
// other key (a colour) finds the same entry.
#pragma once

#include "core/content_key.h"
#include "core/json_document.h"
#include "core/parameter_table.h"

namespace limner {

// Adds to `hasher`, for each prepared() key of `table`, its key and its value
// in `object` (the declared default where absent; a nested object's or
// array's whole value). Numbers count by value (2 and 2.0 alike). `object`
// may be null (every key absent).
void add_prepared_parameters(ContentHasher& hasher, const ParameterTable& table, const Json& object);

}  // namespace limner
