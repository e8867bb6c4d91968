// Per-mesh, view-independent preparation of the watercolor look (Lum & Ma
// 2001, §4), kept in the render's cache; see surface_preparation.h.
#include "look/surface_preparation.h"

#include "core/check.h"
#include "core/random.h"

#include <oneapi/tbb/collaborative_call_once.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <optional>
#include <tuple>

namespace limner {

bool LicTextureKey::operator<(const LicTextureKey& other) const {
  auto tied = [](const LicTextureKey& k) {
    return std::tie(k.follow, k.noise.noise_scale, k.noise.octaves, k.noise.seed, k.before.gain, k.before.bias,
                    k.lic.length, k.lic.step, k.lic.kernel);
  };
  return tied(*this) < tied(other);
}

void LicTextureKey::add_to(ContentHasher& hasher) const {
  hasher.add(uint64_t(follow)).add(double(noise.noise_scale)).add(uint64_t(noise.octaves)).add(uint64_t(noise.seed));
  hasher.add(double(before.gain)).add(double(before.bias));
  hasher.add(double(lic.length)).add(double(lic.step)).add(uint64_t(lic.kernel));
}

ScalarField3D lic_source_field(const LicTextureKey& key, const SourceLocation& where) {
  const NoiseTexture noise(key.noise, where);
  const GainBias before = key.before;
  if (before.is_identity()) return [noise](const Vec3f& p) { return noise.evaluate(p); };
  return [noise, before](const Vec3f& p) { return before.apply(noise.evaluate(p)); };
}

struct PreparedSurface::LazyStreamlines {
  tbb::collaborative_once_flag once;
  std::optional<SurfaceStreamlines> value;
};

PreparedSurface::PreparedSurface(std::shared_ptr<const RefinedSurface> refined, const OrientationOptions& orientation,
                                 const SourceLocation& where)
    : refined_(std::move(refined)), mesh_(refined_->mesh()) {
  const CurvatureField& curvature = refined_->curvature();
  max_field_ = orient_direction_field(*mesh_, refined_->adjacency(), curvature.d1, curvature.normals, curvature.k1,
                                      curvature.k2, orientation, where);
  // d2 = N × d1 is the geometry module's frame, so orienting d1 orients d2.
  min_direction_.resize(mesh_->vertex_count());
  for (size_t v = 0; v < min_direction_.size(); ++v) {
    const Vec3f d2 = curvature.normals[v].cross(max_field_.direction[v]);
    min_direction_[v] = d2.squaredNorm() > 0.0f ? Vec3f(d2.normalized()) : Vec3f::Zero();
  }
  for (auto& lazy : streamlines_) lazy = std::make_unique<LazyStreamlines>();
}

const SurfaceStreamlines& PreparedSurface::streamlines(PrincipalDirection which) const {
  LazyStreamlines& lazy = *streamlines_[which == PrincipalDirection::Max ? 0 : 1];
  tbb::collaborative_call_once(lazy.once, [&] {
    tbb::this_task_arena::isolate([&] { lazy.value.emplace(*mesh_, adjacency(), direction(which)); });
  });
  return *lazy.value;
}

std::vector<std::shared_ptr<const LicTexture>> PreparedSurface::lic_textures(std::span<const LicTextureKey> keys,
                                                                             const SourceLocation& where) const {
  // Bad parameters are reported before any work.
  for (const LicTextureKey& key : keys) {
    NoiseTexture(key.noise, where);
    validate_lic_params(key.lic, where);
  }
  std::map<LicTextureKey, std::shared_ptr<const LicTexture>> textures;
  std::vector<LicTextureKey> missing;
  for (const LicTextureKey& key : keys)
    if (std::find(missing.begin(), missing.end(), key) == missing.end()) missing.push_back(key);
  while (!missing.empty()) {
    // One tracing pass for every texture that shares the first one's streamlines and LIC parameters.
    const LicTextureKey first = missing.front();
    std::vector<LicTextureKey> batch, rest;
    for (const LicTextureKey& key : missing) {
      const bool shares = key.follow == first.follow && key.lic.length == first.lic.length &&
                          key.lic.step == first.lic.step && key.lic.kernel == first.lic.kernel;
      (shares ? batch : rest).push_back(key);
    }
    std::vector<ScalarField3D> fields;
    for (const LicTextureKey& key : batch) fields.push_back(lic_source_field(key, where));
    std::vector<LicTexture> built;
    const SurfaceStreamlines& along = streamlines(first.follow);
    tbb::this_task_arena::isolate([&] { built = LicTexture::build(along, fields, first.lic); });
    for (size_t i = 0; i < batch.size(); ++i)
      built[i].add_patches(along, fields[i], first.lic, kLicPatchSpacing * batch[i].noise.noise_scale);
    for (size_t i = 0; i < batch.size(); ++i)
      textures.emplace(batch[i], std::make_shared<const LicTexture>(std::move(built[i])));
    missing = std::move(rest);
  }
  std::vector<std::shared_ptr<const LicTexture>> result;
  for (const LicTextureKey& key : keys) result.push_back(textures.at(key));
  return result;
}

size_t PreparedSurface::bytes() const {
  // Per vertex: the curvature field (k1, k2, d1, d2, normals), the oriented
  // field and d2, and about as much again for adjacency and streamlines.
  return mesh_->vertex_count() * 2 * (2 * sizeof(float) + 5 * sizeof(Vec3f));
}

std::shared_ptr<const PreparedSurface> prepare_surface(const std::shared_ptr<const RefinedSurface>& refined,
                                                       const OrientationOptions& orientation,
                                                       const SourceLocation& where) {
  std::shared_ptr<const PreparedSurface> made;
  tbb::this_task_arena::isolate([&] { made = std::make_shared<const PreparedSurface>(refined, orientation, where); });
  return made;
}

std::shared_ptr<const PreparedSurface> prepare_surface(const TriangleMesh& control, int level,
                                                       const OrientationOptions& orientation,
                                                       const SourceLocation& where) {
  return prepare_surface(std::make_shared<const RefinedSurface>(std::make_shared<const TriangleMesh>(control), level, where),
                         orientation, where);
}

std::shared_ptr<const PreparedSurface> prepare_object_surface(const PreparedObject& object,
                                                              const OrientationOptions& orientation,
                                                              const ContentKey& orientation_key, ContentKey& key) {
  const SourceLocation where = object.desc ? object.desc->where : SourceLocation{};
  // A deforming object is prepared once, on its rest mesh (the paint lives in
  // object space on the surface, Lum & Ma 2001 §4), and shaded on whichever
  // shape this frame gives it: same triangles, same vertex order.
  if (!object.paint_surface) {
    LIMNER_CHECK(object.render_mesh, "watercolor: an object has no mesh to prepare");
    return prepare_surface(std::make_shared<const RefinedSurface>(object.render_mesh, 0, where), orientation, where);
  }
  if (!object.cache) return prepare_surface(object.paint_surface, orientation, where);
  key = ContentHasher().add(object.paint_key).add(orientation_key).key();
  return object.cache->get<PreparedSurface>("surface", key, [&] {
    std::shared_ptr<const PreparedSurface> surface = prepare_surface(object.paint_surface, orientation, where);
    const size_t bytes = surface->bytes();
    return Prepared<PreparedSurface>{std::move(surface), bytes};
  });
}

namespace {

// The textures of one prepare: what prepared_lic_textures keeps.
struct LicTextureSet {
  std::vector<std::shared_ptr<const LicTexture>> textures;
};

}  // namespace

std::vector<std::shared_ptr<const LicTexture>> prepared_lic_textures(PreparationCache* cache, const ContentKey& surface_key,
                                                                     const PreparedSurface& surface,
                                                                     std::span<const LicTextureKey> keys,
                                                                     const SourceLocation& where) {
  if (!cache || keys.empty()) return surface.lic_textures(keys, where);
  ContentHasher hasher;
  hasher.add(surface_key).add(uint64_t(keys.size()));
  for (const LicTextureKey& key : keys) key.add_to(hasher);
  return cache
      ->get<LicTextureSet>("lic textures", hasher.key(),
                           [&] {
                             auto set = std::make_shared<LicTextureSet>();
                             set->textures = surface.lic_textures(keys, where);
                             // A value per vertex of the surface per texture.
                             const size_t bytes = set->textures.size() * surface.mesh().vertex_count() * sizeof(float);
                             return Prepared<LicTextureSet>{std::move(set), bytes};
                           })
      ->textures;
}

}  // namespace limner
