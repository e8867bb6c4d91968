#include "geometry/refined_level_surface_factory.h"

#include <opensubdiv/bfr/vertexDescriptor.h>

namespace limner {

namespace Bfr = OpenSubdiv::Bfr;
namespace Far = OpenSubdiv::Far;

namespace {

Bfr::SurfaceFactory::Options factory_options() {
  Bfr::SurfaceFactory::Options options;
  options.EnableCaching(false);  // caching pays off for irregular patches; these are regular
  return options;
}

// Position of `face` among the faces of `vertex` (Far orders them
// counter-clockwise, a boundary vertex's from its leading boundary edge:
// the order Bfr's VertexDescriptor expects for a manifold vertex).
int position_around(const Far::TopologyLevel& level, int vertex, int face) {
  const auto faces = level.GetVertexFaces(vertex);
  for (int i = 0; i < faces.size(); ++i)
    if (faces[i] == face) return i;
  return -1;
}

}  // namespace

RefinedLevelSurfaceFactory::RefinedLevelSurfaceFactory(const Far::TopologyRefiner& refiner)
    : Bfr::SurfaceFactory(refiner.GetSchemeType(), refiner.GetSchemeOptions(), factory_options()),
      level_(refiner.GetLevel(refiner.GetMaxLevel())) {}

bool RefinedLevelSurfaceFactory::isFaceHole(Index face) const { return level_.IsFaceHole(face); }

int RefinedLevelSurfaceFactory::getFaceSize(Index face) const { return level_.GetFaceVertices(face).size(); }

int RefinedLevelSurfaceFactory::getFaceVertexIndices(Index face, Index vertex_indices[]) const {
  const auto vertices = level_.GetFaceVertices(face);
  for (int i = 0; i < vertices.size(); ++i) vertex_indices[i] = vertices[i];
  return vertices.size();
}

int RefinedLevelSurfaceFactory::getFaceFVarValueIndices(Index, FVarID, Index[]) const { return 0; }

int RefinedLevelSurfaceFactory::populateFaceVertexDescriptor(Index face, int corner,
                                                             Bfr::VertexDescriptor* descriptor) const {
  const int vertex = level_.GetFaceVertices(face)[corner];
  const auto faces = level_.GetVertexFaces(vertex);
  const bool manifold = !level_.IsVertexNonManifold(vertex);
  descriptor->Initialize(faces.size());
  descriptor->SetManifold(manifold);
  descriptor->SetBoundary(level_.IsVertexBoundary(vertex));
  for (int i = 0; i < faces.size(); ++i) descriptor->SetIncidentFaceSize(i, level_.GetFaceVertices(faces[i]).size());
  if (level_.GetVertexSharpness(vertex) > 0.0f) descriptor->SetVertexSharpness(level_.GetVertexSharpness(vertex));
  if (manifold) {
    const auto edges = level_.GetVertexEdges(vertex);
    for (int i = 0; i < edges.size(); ++i)
      if (level_.GetEdgeSharpness(edges[i]) > 0.0f) descriptor->SetManifoldEdgeSharpness(i, level_.GetEdgeSharpness(edges[i]));
  }
  descriptor->Finalize();
  return position_around(level_, vertex, face);
}

int RefinedLevelSurfaceFactory::getFaceVertexIncidentFaceVertexIndices(Index face, int corner,
                                                                       Index vertex_indices[]) const {
  const int vertex = level_.GetFaceVertices(face)[corner];
  const auto faces = level_.GetVertexFaces(vertex);
  const auto local = level_.GetVertexFaceLocalIndices(vertex);
  int written = 0;
  for (int i = 0; i < faces.size(); ++i) {
    const auto vertices = level_.GetFaceVertices(faces[i]);
    const int size = vertices.size();
    for (int k = 0; k < size; ++k) vertex_indices[written++] = vertices[(local[i] + k) % size];
  }
  return written;
}

int RefinedLevelSurfaceFactory::getFaceVertexIncidentFaceFVarValueIndices(Index, int, FVarID, Index[]) const {
  return 0;
}

}  // namespace limner
