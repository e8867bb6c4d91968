// Internal to the geometry module: a Bfr::SurfaceFactory whose mesh is the
// last level of a uniformly refined Far::TopologyRefiner (Bfr's own
// RefinerSurfaceFactory only reads the base level), so that the limit
// surface can be evaluated face by face on the refined mesh without
// rebuilding its topology.
#pragma once

#include <opensubdiv/bfr/surfaceFactory.h>
#include <opensubdiv/far/topologyRefiner.h>

namespace limner {

class RefinedLevelSurfaceFactory : public OpenSubdiv::Bfr::SurfaceFactory {
 public:
  // `refiner` must outlive the factory and have full topology in its last level.
  explicit RefinedLevelSurfaceFactory(const OpenSubdiv::Far::TopologyRefiner& refiner);

 protected:
  bool isFaceHole(Index face) const override;
  int getFaceSize(Index face) const override;
  int getFaceVertexIndices(Index face, Index vertex_indices[]) const override;
  int getFaceFVarValueIndices(Index face, FVarID, Index fvar_indices[]) const override;
  int populateFaceVertexDescriptor(Index face, int corner, OpenSubdiv::Bfr::VertexDescriptor* descriptor) const override;
  int getFaceVertexIncidentFaceVertexIndices(Index face, int corner, Index vertex_indices[]) const override;
  int getFaceVertexIncidentFaceFVarValueIndices(Index face, int corner, FVarID, Index fvar_indices[]) const override;

 private:
  const OpenSubdiv::Far::TopologyLevel& level_;
};

}  // namespace limner
