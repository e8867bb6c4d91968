// The view-independent part of the watercolor look (Lum & Ma 2001, §4), per
// mesh: on the refined surface the renderer traces (Loop subdivision and the
// principal curvatures and directions of its limit surface, or Rusinkiewicz
// 2004 on a mesh rendered as given: geometry/refined_surface.h), the
// principal direction made a consistently oriented, smoothed vector field,
// streamlines along it, and Fast LIC textures of object-space noise.
//
// Everything here is cached process-wide, so every pixel, frame and
// re-render reuses it:
// - a PreparedSurface is keyed by the control mesh's content (a 128-bit
//   fingerprint of its positions, normals and triangles, and its sizes), the
//   subdivision level and the orientation options. Keying by content rather
//   than by address means a scene loaded again (a preview's re-render, the
//   next frame) finds its meshes prepared, and a freed mesh's address being
//   reused can never return a stale surface;
// - its streamlines (one set per followed direction) and LIC textures (keyed
//   by everything that changes their values: direction, noise, gain/bias
//   before LIC, kernel, length, step) are built on first use and kept with it.
// The cache keeps every surface still in use (held by a look) and, of the
// others, the kSurfaceCacheCapacity most recently used.
//
// Vertex correspondence: a PreparedSurface is built on a RefinedSurface, the
// one the renderer traces (PreparedObject::paint_surface), so the renderer's
// triangle and barycentrics index its mesh by construction. A surface found
// by content was built on an equal control mesh at the same level, whose
// subdivision is the same (it is deterministic); nothing is subdivided twice
// and nothing is compared afterwards.
//
// Thread safety: every function may be called concurrently. Work for one
// key is done once; concurrent callers for the same key join it (oneTBB's
// collaborative_call_once) and all work runs in task isolation, so nested
// parallelism cannot deadlock.
#pragma once

#include "geometry/curvature.h"
#include "geometry/direction_field.h"
#include "geometry/mesh_adjacency.h"
#include "geometry/refined_surface.h"
#include "look/look.h"
#include "texture/gain_bias.h"
#include "texture/lic_texture.h"
#include "texture/noise_texture.h"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace limner {

// The principal direction a texture follows: of k1 (largest curvature) or of k2.
enum class PrincipalDirection { Max, Min };

// Everything that decides a LIC texture's values on a given surface.
struct LicTextureKey {
  PrincipalDirection follow = PrincipalDirection::Max;
  NoiseTextureParams noise;
  GainBias before;  // applied to the noise before LIC
  LicParams lic;

  bool operator<(const LicTextureKey& other) const;
  bool operator==(const LicTextureKey& other) const { return !(*this < other) && !(other < *this); }
};

// The field LIC convolves for `key`: gain/bias(noise(p)), in [0, 1].
ScalarField3D lic_source_field(const LicTextureKey& key, const SourceLocation& where = {});

// How far apart a LIC texture's values may be, in noise scales: a triangle
// with a longer edge gets a patch of texels (texture/lic_patches.h) this far
// apart, so the mesh never shows through: a 12-triangle cube, a CAD part's
// long thin triangles and a fine scan give the same wash.
inline constexpr float kLicPatchSpacing = 0.5f;

class PreparedSurface {
 public:
  // Orients the direction field of `refined` (its curvature made now if it
  // was not); streamlines and textures come on first use.
  PreparedSurface(std::shared_ptr<const RefinedSurface> refined, const OrientationOptions& orientation,
                  const SourceLocation& where);

  // The subdivided mesh (level 0: the control mesh).
  const TriangleMesh& mesh() const { return *mesh_; }
  int level() const { return refined_->level(); }
  const RefinedSurface& refined() const { return *refined_; }
  const MeshAdjacency& adjacency() const { return refined_->adjacency(); }
  // Per vertex: k1 ≥ k2 (convex positive), raw d1, d2, the normals used.
  const CurvatureField& curvature() const { return refined_->curvature(); }
  // The oriented, smoothed d1 field (with reliability per vertex).
  const OrientedField& max_field() const { return max_field_; }
  // Oriented unit direction per vertex: d1 as oriented, or d2 = N × d1 (so
  // one orientation serves both and dir1 ⟂ dir2 everywhere).
  const std::vector<Vec3f>& direction(PrincipalDirection which) const {
    return which == PrincipalDirection::Max ? max_field_.direction : min_direction_;
  }

  // Streamlines along `which`, built on first use.
  const SurfaceStreamlines& streamlines(PrincipalDirection which) const;

  // Fast LIC textures for `keys` (in that order), built on first use: keys
  // that share a direction and LIC parameters are built in one tracing pass.
  // Triangles with an edge longer than kLicPatchSpacing × the key's noise
  // scale get patches (texture/lic_patches.h), filled as the render meets them.
  std::vector<std::shared_ptr<const LicTexture>> lic_textures(std::span<const LicTextureKey> keys,
                                                              const SourceLocation& where = {}) const;

 private:
  std::shared_ptr<const RefinedSurface> refined_;
  std::shared_ptr<const TriangleMesh> mesh_;  // refined_->mesh()
  OrientedField max_field_;
  std::vector<Vec3f> min_direction_;

  struct LazyStreamlines;
  std::unique_ptr<LazyStreamlines> streamlines_[2];
  mutable std::mutex textures_mutex_;
  mutable std::map<LicTextureKey, std::shared_ptr<const LicTexture>> textures_;
};

inline constexpr size_t kSurfaceCacheCapacity = 16;

// The prepared surface of `refined`, from the process-wide cache (by its
// control mesh's content and level) or made now. Throws BadInput (at
// `where`) like subdivide_with_curvature and orient_direction_field.
std::shared_ptr<const PreparedSurface> prepare_surface(const std::shared_ptr<const RefinedSurface>& refined,
                                                       const OrientationOptions& orientation,
                                                       const SourceLocation& where = {});
// The same for a copy of `control` Loop-subdivided `level` times (tests and
// benchmarks that have no renderer's surface).
std::shared_ptr<const PreparedSurface> prepare_surface(const TriangleMesh& control, int level,
                                                       const OrientationOptions& orientation,
                                                       const SourceLocation& where = {});

// The prepared surface for an object as RenderScene prepared it: on its
// paint surface (the rest mesh's for a deforming object), or, for an object
// made without one, on its traced mesh as given.
std::shared_ptr<const PreparedSurface> prepare_object_surface(const PreparedObject& object,
                                                              const OrientationOptions& orientation);

struct SurfaceCacheStats {
  uint64_t surface_hits = 0, surface_misses = 0;  // prepare_surface lookups
  uint64_t textures_built = 0;                    // LIC textures made (all surfaces)
  size_t surfaces = 0;                            // held now
};
SurfaceCacheStats surface_cache_stats();
// Drops every cached surface (surfaces still held elsewhere stay valid) and
// resets the statistics; for benchmarks that time a cold preparation.
void clear_surface_cache();

}  // namespace limner
