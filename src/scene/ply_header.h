// What a PLY file declares before its data (Turk's PLY format, as Greg
// Turk's ply.c and the Stanford scans write it), and a reader for the one
// element Assimp 5.2 reads wrongly: `tristrips`, triangle strips of vertex
// indices where −1 restarts a strip (Assimp keeps only the first triangle).
#pragma once

#include "core/error.h"
#include "geometry/triangle_mesh.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace limner {

struct PlyProperty {
  std::string name;
  std::string type;        // char, uchar, short, ushort, int, uint, float, double (or int8, uint8, … float32, float64)
  bool list = false;
  std::string count_type;  // the type of a list's length
};

struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;  // ascii, binary_little_endian, binary_big_endian
  std::vector<PlyElement> elements;
  size_t data_offset = 0;  // bytes from the start of the file to the first element's data

  const PlyElement* element(const std::string& name) const;
};

// The header of `file`; empty when it is not a PLY file or its header is
// malformed: a line that is not format, element, property, comment,
// obj_info or end_header, or a property of an unknown type.
std::optional<PlyHeader> read_ply_header(const std::filesystem::path& file);

// The `vertex` positions (x, y, z), normals (nx, ny, nz) and texture
// coordinates (u, v or s, t) and the `tristrips` of a PLY file, strips turned
// into triangles with alternating winding (the first counter-clockwise) and
// their zero-area stitching triangles dropped. BadInput at `where` for data
// that does not match the header.
TriangleMesh read_ply_triangle_strips(const std::filesystem::path& file, const PlyHeader& header,
                                      const SourceLocation& where);

// Walks the data of a PLY file and throws BadInput
// at `where` for what Assimp 5.2 would abort or read past on: data shorter than
// the header says, a face with no vertices, a vertex index out of range.
void check_ply_faces(const std::filesystem::path& file, const PlyHeader& header, const SourceLocation& where);

}  // namespace limner
