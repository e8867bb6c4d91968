// A mesh's content as a preparation cache key (core/preparation_cache.h),
// and about how many bytes it holds.
#pragma once

#include "core/content_key.h"
#include "geometry/triangle_mesh.h"

#include <cstddef>

namespace limner {

// Every array of `mesh` (positions, triangles, normals, both UV sets,
// colours); not its name, which changes nothing prepared from it.
ContentKey mesh_content_key(const TriangleMesh& mesh);

// The bytes of its arrays.
size_t mesh_bytes(const TriangleMesh& mesh);

}  // namespace limner
