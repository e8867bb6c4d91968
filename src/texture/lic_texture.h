// Precomputed surface LIC, the fast path: Fast LIC (Stalling & Hege,
// "Fast and Resolution Independent Line Integral Convolution", SIGGRAPH 1995)
// on the mesh's vertices, as Lum & Ma 2001 §6 suggest for speed. Values live
// at the vertices and shading interpolates them barycentrically, so detail is
// limited to the mesh's vertex density (the watercolor look renders the
// subdivided mesh), except in triangles given patches (add_patches,
// lic_patches.h): texel grids of exact LIC inside triangles too coarse for
// the noise.
//
// Fast LIC: one long streamline, sampled every h, serves every vertex it
// passes. With samples f_j = f(σ(j·h)), the convolution at sample i is a
// window sum, computed in O(1) from prefix sums along the streamline:
//   Box:  I_i = Σ_{|j−i|≤n} f_j / N_i
//   Hann: k(s_j − s_i) = ½(1 + cos a_j cos a_i + sin a_j sin a_i), a_j = π j h / L,
//         so I_i = (F + cos a_i F_c + sin a_i F_s) / (N + cos a_i C + sin a_i S)
//         with F, F_c, F_s the window sums of f_j, f_j cos a_j, f_j sin a_j and
//         N, C, S those of 1, cos a_j, sin a_j (exact, not an approximation of Hann).
// n = floor(L / h); windows are cut where the streamline really ends, like
// the exact path. Each vertex takes the value of the sample closest to it
// among the samples that fall in its triangles; vertices not yet within
// kCoverageRadius·h of a sample seed new streamlines (Stalling & Hege's
// "hit" rule), so a seed vertex gets the exact path's value (up to rounding)
// and every other vertex the value at a point within kCoverageRadius·h of it
// ("sample phase"). A streamline is traced on while it keeps covering new
// vertices, then n + 1 samples more for the last windows; samples within n
// of such a cut end serve no vertex.
//
// Determinism: vertices are grouped into fixed blocks of kBlockSize
// consecutive vertices in Morton (Z-curve) order of their positions, so a
// block is a compact patch of surface. Blocks run in parallel; within a block
// seeds go in that order and streamlines only write the block's own
// vertices. No value depends on the thread count or the schedule.
//
// Cost (torus, 102k vertices, automatic step = mean edge / 2, n = 35, one
// thread, -O2): about 4 field evaluations and traced steps per vertex
// instead of 2n + 1 = 71, 0.12 s against 1.7 s for build_exact; mean
// |fast − exact| 0.0024, max 0.02, for one-octave noise of scale 0.25.

#pragma once

#include "texture/lic_patches.h"
#include "texture/surface_lic.h"

#include <memory>
#include <span>
#include <vector>

namespace limner {

// What a build did (for benchmarks and tuning).
struct LicBuildStats {
  size_t streamlines = 0;  // seeds traced
  size_t samples = 0;      // points at which the field was evaluated (per field)
};

class LicTexture {
 public:
  static constexpr int kBlockSize = 16384;  // larger: fewer cut streamlines, less parallelism
  // A vertex needs a seed until a sample comes this close, in steps h.
  static constexpr float kCoverageRadius = 1.0f;

  // Fast LIC of `field` at every vertex. Throws BadInput for bad params.
  static LicTexture build(const SurfaceStreamlines& streamlines, const ScalarField3D& field,
                          const LicParams& params, LicBuildStats* stats = nullptr);
  // Several fields (e.g. one per paint layer) along the same streamlines: one
  // tracing pass, textures in the order of `fields`.
  static std::vector<LicTexture> build(const SurfaceStreamlines& streamlines, std::span<const ScalarField3D> fields,
                                       const LicParams& params, LicBuildStats* stats = nullptr);
  // The exact path (lic_at_point) at every vertex, in parallel: the reference
  // Fast LIC is tested against; about (2n + 1) / (samples per vertex of Fast
  // LIC) times slower.
  static LicTexture build_exact(const SurfaceStreamlines& streamlines, const ScalarField3D& field,
                                const LicParams& params);

  LicTexture() = default;  // empty: evaluate only a built texture
  bool empty() const { return values_.empty(); }

  // Gives the triangles with an edge longer than `spacing` texels of exact LIC
  // (lic_patches.h), of `field` (the one this texture was built from) along
  // `streamlines` (the same; they must outlive the texture) with `params`.
  // Where no triangle is that coarse the texture stays as it was (patches() null).
  void add_patches(const SurfaceStreamlines& streamlines, ScalarField3D field, const LicParams& params,
                   float spacing) {
    auto patches = std::make_shared<const LicPatches>(streamlines, std::move(field), params, spacing, values_);
    if (patches->patched_triangles() > 0 || patches->exact_triangles() > 0) patches_ = std::move(patches);
  }
  const LicPatches* patches() const { return patches_.get(); }

  // Barycentric interpolation of the vertex values (Embree's u, v), or of a
  // patch's texels. Apply the post-LIC gain/bias to this value (after
  // interpolation, so it can sharpen inside a triangle).
  float evaluate(int triangle, const Vec2f& barycentric) const {
    if (patches_ && patches_->resolution(triangle) != 1) return patches_->evaluate(triangle, barycentric);
    const Vec3i& tri = (*triangles_)[triangle];
    return (1.0f - barycentric.x() - barycentric.y()) * values_[tri[0]] + barycentric.x() * values_[tri[1]] +
           barycentric.y() * values_[tri[2]];
  }
  const std::vector<float>& vertex_values() const { return values_; }

 private:
  LicTexture(std::shared_ptr<const std::vector<Vec3i>> triangles, std::vector<float> values)
      : triangles_(std::move(triangles)), values_(std::move(values)) {}

  std::shared_ptr<const std::vector<Vec3i>> triangles_;
  std::vector<float> values_;
  std::shared_ptr<const LicPatches> patches_;  // null: vertex values only
};

}  // namespace limner
