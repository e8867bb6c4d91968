// The view-independent part of the watercolor look (Lum & Ma 2001, §4), per
// mesh: on the refined surface the renderer traces (Loop subdivision and the
// principal curvatures and directions of its limit surface, or Rusinkiewicz
// 2004 on a mesh rendered as given: geometry/refined_surface.h), the
// principal direction made a consistently oriented, smoothed vector field,
// streamlines along it, and Fast LIC textures of object-space noise.
//
// What is made here is kept in the render's PreparationCache
// (core/preparation_cache.h), so every pixel, frame and re-render reuses it:
// - "surface": a PreparedSurface, keyed by its refined surface's key (the
//   control mesh's content and the level: PreparedObject::paint_key) and the
//   orientation's parameters, those declared prepared() in its table
//   (WatercolorParameters::orientation_key). A scene loaded again (a
//   preview's re-render, the next frame) finds its meshes prepared, and a
//   freed mesh's address being reused can never return a stale surface;
// - "lic textures": the Fast LIC textures one object's layers ask for on a
//   surface, keyed by the surface's key and every value that changes them
//   (direction, noise, gain/bias before LIC, kernel, length, step: the
//   LicTextureKey each layer resolves for the object's size).
// Its streamlines (one set per followed direction) are built on first use
// and kept with the surface.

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
  void add_to(ContentHasher& hasher) const;  // the same values operator< compares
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

  // Fast LIC textures for `keys` (in that order), built now: keys that share
  // a direction and LIC parameters are built in one tracing pass, and equal
  // keys share one texture. Triangles with an edge longer than
  // kLicPatchSpacing × the key's noise scale get patches
  // (texture/lic_patches.h), filled as the render meets them.
  std::vector<std::shared_ptr<const LicTexture>> lic_textures(std::span<const LicTextureKey> keys,
                                                              const SourceLocation& where = {}) const;
  // About how many bytes it holds (its fields and streamlines, not the textures).
  size_t bytes() const;

 private:
  std::shared_ptr<const RefinedSurface> refined_;
  std::shared_ptr<const TriangleMesh> mesh_;  // refined_->mesh()
  OrientedField max_field_;
  std::vector<Vec3f> min_direction_;

  struct LazyStreamlines;
  std::unique_ptr<LazyStreamlines> streamlines_[2];
};

// The prepared surface of `refined`, made now (tests and benchmarks that
// have no render's cache). Throws BadInput (at `where`) like
// subdivide_with_curvature and orient_direction_field.
std::shared_ptr<const PreparedSurface> prepare_surface(const std::shared_ptr<const RefinedSurface>& refined,
                                                       const OrientationOptions& orientation,
                                                       const SourceLocation& where = {});
// The same for a copy of `control` Loop-subdivided `level` times.
std::shared_ptr<const PreparedSurface> prepare_surface(const TriangleMesh& control, int level,
                                                       const OrientationOptions& orientation,
                                                       const SourceLocation& where = {});

// The prepared surface for an object as RenderScene prepared it: on its
// paint surface (the rest mesh's for a deforming object), or, for an object
// made without one, on its traced mesh as given; from the object's cache
// (kind "surface", keyed by its paint_key and `orientation_key`) when it
// has one. Sets `key` to the surface's key there.
std::shared_ptr<const PreparedSurface> prepare_object_surface(const PreparedObject& object,
                                                              const OrientationOptions& orientation,
                                                              const ContentKey& orientation_key, ContentKey& key);

// surface.lic_textures(keys), from `cache` (kind "lic textures", keyed by
// `surface_key` and the keys) when it is not null.
std::vector<std::shared_ptr<const LicTexture>> prepared_lic_textures(PreparationCache* cache, const ContentKey& surface_key,
                                                                     const PreparedSurface& surface,
                                                                     std::span<const LicTextureKey> keys,
                                                                     const SourceLocation& where = {});

}  // namespace limner
