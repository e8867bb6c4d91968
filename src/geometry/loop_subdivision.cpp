// Loop subdivision: C. Loop, "Smooth Subdivision Surfaces Based on
// Triangles", MS thesis, University of Utah, 1987 — through OpenSubdiv Far
// (uniform refinement, then limit positions and tangents).
#include "geometry/loop_subdivision.h"

#include "core/stop_request.h"
#include "geometry/loop_refinement.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <mutex>

namespace limner {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

// A primvar of N doubles in the form PrimvarRefiner expects.
template <int N>
struct Primvar {
  double value[N];
  void Clear(void* = nullptr) {
    for (double& x : value) x = 0.0;
  }
  void AddWithWeight(const Primvar& source, double weight) {
    for (int i = 0; i < N; ++i) value[i] += weight * source.value[i];
  }
};

// OpenSubdiv reports topology problems by printing; library code must not
// print, and a failed refiner is reported as an Error by the caller instead.
void silence_opensubdiv() {
  static std::once_flag once;
  std::call_once(once, [] {
    Far::SetErrorCallback([](Far::ErrorType, const char*) {});
    Far::SetWarningCallback([](const char*) {});
  });
}

// Refines a vertex primvar through every level, then takes it to the limit;
// tangents (if wanted) are the limit tangents.
// `values` is left holding the last level's refined values.
template <int N>
std::vector<Primvar<N>> refine_to_limit(const Far::TopologyRefiner& refiner, std::vector<Primvar<N>>& values,
                                        std::vector<Primvar<N>>* tangent1, std::vector<Primvar<N>>* tangent2) {
  const Far::PrimvarRefinerReal<double> primvar_refiner(refiner);
  for (int level = 1; level <= refiner.GetMaxLevel(); ++level) {
    throw_if_stop_requested();
    std::vector<Primvar<N>> refined(refiner.GetLevel(level).GetNumVertices());
    const Primvar<N>* source = values.data();
    Primvar<N>* destination = refined.data();
    primvar_refiner.Interpolate(level, source, destination);
    values = std::move(refined);
  }
  throw_if_stop_requested();
  std::vector<Primvar<N>> limit(values.size());
  const Primvar<N>* source = values.data();
  Primvar<N>* destination = limit.data();
  if (tangent1 && tangent2) {
    tangent1->resize(values.size());
    tangent2->resize(values.size());
    Primvar<N>* destination_tangent1 = tangent1->data();
    Primvar<N>* destination_tangent2 = tangent2->data();
    primvar_refiner.Limit(source, destination, destination_tangent1, destination_tangent2);
  } else {
    primvar_refiner.Limit(source, destination);
  }
  return limit;
}

}  // namespace

Sdc::Options loop_scheme_options() {
  Sdc::Options options;
  options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  return options;
}

LoopRefinement refine_loop(const TriangleMesh& control, int level, const SourceLocation& where) {
  validate_mesh(control, where);
  const std::string label = control.name.empty() ? std::string("mesh") : "mesh '" + control.name + "'";
  if (level < 1)
    throw_input_error(where, "subdivision level " + std::to_string(level) + " for " + label + " must be at least 1");
  // Counted in floating point so that no level, however large, overflows.
  const double refined_triangles = double(control.triangles.size()) * std::pow(4.0, double(level));
  if (refined_triangles > double(kMaxSubdividedTriangles))
    throw_input_error(where, "subdividing " + label + " (" + std::to_string(control.triangles.size()) +
                                 " triangles) " + std::to_string(level) + " times would exceed " +
                                 std::to_string(kMaxSubdividedTriangles) + " triangles");

  LoopRefinement result;
  std::vector<int> face_vertices;
  for (size_t t = 0; t < control.triangles.size(); ++t) {
    const Vec3i& tri = control.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) continue;
    result.base_triangles.push_back(int(t));
    face_vertices.insert(face_vertices.end(), {tri[0], tri[1], tri[2]});
  }
  if (result.base_triangles.empty()) throw_input_error(where, label + " has no triangle with three distinct vertices");
  const size_t base_faces = result.base_triangles.size();

  silence_opensubdiv();
  const std::vector<int> vertices_per_face(base_faces, 3);
  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = int(control.positions.size());
  descriptor.numFaces = int(base_faces);
  descriptor.numVertsPerFace = vertices_per_face.data();
  descriptor.vertIndicesPerFace = face_vertices.data();
  const Sdc::Options scheme_options = loop_scheme_options();
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  result.refiner.reset(Factory::Create(descriptor, Factory::Options(Sdc::SCHEME_LOOP, scheme_options)));
  if (!result.refiner) throw_input_error(where, "OpenSubdiv cannot build the topology of " + label);
  Far::TopologyRefiner::UniformOptions uniform(level);
  uniform.fullTopologyInLastLevel = true;  // Limit() needs the last level's full topology
  // OpenSubdiv refines all levels in one call (seconds at level 5 of a large
  // mesh); the stop request is polled around it and between the later steps.
  throw_if_stop_requested();
  result.refiner->RefineUniform(uniform);
  throw_if_stop_requested();

  const Far::TopologyLevel& last = result.refiner->GetLevel(level);
  const int vertex_count = last.GetNumVertices();
  TriangleMesh& mesh = result.mesh;
  // Texture coordinates and vertex colours refined and taken to the limit as the positions are.
  auto refine_attribute = [&]<int N, typename Value>(const std::vector<Value>& values, std::vector<Value>& out) {
    if (values.empty()) return;
    std::vector<Primvar<N>> primvars(values.size());
    for (size_t v = 0; v < values.size(); ++v)
      for (int i = 0; i < N; ++i) primvars[v].value[i] = values[v][i];
    const std::vector<Primvar<N>> limit = refine_to_limit<N>(*result.refiner, primvars, nullptr, nullptr);
    out.resize(vertex_count);
    for (int v = 0; v < vertex_count; ++v)
      for (int i = 0; i < N; ++i) out[v][i] = float(limit[v].value[i]);
  };
  std::vector<Primvar<3>> positions(control.positions.size());
  for (size_t v = 0; v < positions.size(); ++v)
    for (int i = 0; i < 3; ++i) positions[v].value[i] = control.positions[v][i];
  std::vector<Primvar<3>> tangent1, tangent2, limit_positions;
  // OpenSubdiv interpolates a primvar one level at a time on one thread; the
  // primvars are independent, so each goes through the levels on its own
  // (the same arithmetic in the same order as one after the other).
  tbb::parallel_invoke([&] { limit_positions = refine_to_limit<3>(*result.refiner, positions, &tangent1, &tangent2); },
                       [&] { refine_attribute.template operator()<2>(control.uvs, mesh.uvs); },
                       [&] { refine_attribute.template operator()<2>(control.uvs1, mesh.uvs1); },
                       [&] { refine_attribute.template operator()<4>(control.colors, mesh.colors); });
  result.last_level_points.resize(positions.size() * 3);
  for (size_t v = 0; v < positions.size(); ++v)
    for (int i = 0; i < 3; ++i) result.last_level_points[v * 3 + i] = positions[v].value[i];

  mesh.name = control.name;
  mesh.positions.resize(vertex_count);
  mesh.normals.resize(vertex_count);
  mesh.triangles.resize(last.GetNumFaces());
  tbb::parallel_for(tbb::blocked_range<int>(0, last.GetNumFaces()), [&](const tbb::blocked_range<int>& range) {
    throw_if_stop_requested();
    for (int f = range.begin(); f != range.end(); ++f) {
      const auto corners = last.GetFaceVertices(f);
      mesh.triangles[f] = Vec3i(corners[0], corners[1], corners[2]);
    }
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, vertex_count), [&](const tbb::blocked_range<int>& range) {
    throw_if_stop_requested();
    for (int v = range.begin(); v != range.end(); ++v) {
      const Vec3d p(limit_positions[v].value[0], limit_positions[v].value[1], limit_positions[v].value[2]);
      const Vec3d t1(tangent1[v].value[0], tangent1[v].value[1], tangent1[v].value[2]);
      const Vec3d t2(tangent2[v].value[0], tangent2[v].value[1], tangent2[v].value[2]);
      mesh.positions[v] = p.cast<float>();
      const Vec3d n = t1.cross(t2);
      const double length = n.norm();
      // A zero cross product (degenerate tangents, e.g. an isolated vertex)
      // is marked with a zero normal and replaced from the faces below.
      mesh.normals[v] = length > 0.0 && std::isfinite(length) ? Vec3f((n / length).cast<float>()) : Vec3f::Zero();
    }
  });
  // Fallback normals from the refined faces where the limit tangents failed.
  bool any_missing = false;
  for (const Vec3f& n : mesh.normals) any_missing |= n.isZero();
  if (any_missing) {
    TriangleMesh faces_only = mesh;
    compute_vertex_normals(faces_only);
    for (int v = 0; v < vertex_count; ++v)
      if (mesh.normals[v].isZero()) mesh.normals[v] = faces_only.normals[v];
  }

  return result;
}

TriangleMesh loop_subdivide(const TriangleMesh& mesh, int level, const SourceLocation& where) {
  if (level == 0) {
    validate_mesh(mesh, where);
    TriangleMesh copy = mesh;
    if (!copy.has_normals()) compute_vertex_normals(copy);
    return copy;
  }
  if (level < 0)
    throw_input_error(where, "subdivision level " + std::to_string(level) + " is negative");
  return std::move(refine_loop(mesh, level, where).mesh);
}

}  // namespace limner
