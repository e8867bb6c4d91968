// Per-mesh, view-independent preparation of the watercolor look (Lum & Ma
// 2001, §4) and its process-wide cache; see surface_preparation.h.
#include "look/surface_preparation.h"

#include "core/check.h"
#include "core/idle_eviction.h"
#include "core/random.h"

#include <oneapi/tbb/collaborative_call_once.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cstring>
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

namespace {

std::atomic<uint64_t> textures_built_total{0};

}  // namespace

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
  std::lock_guard<std::mutex> lock(textures_mutex_);
  std::vector<LicTextureKey> missing;
  for (const LicTextureKey& key : keys)
    if (!textures_.count(key) && std::find(missing.begin(), missing.end(), key) == missing.end()) missing.push_back(key);
  while (!missing.empty()) {
    // One tracing pass for every missing texture that shares the first one's streamlines and LIC parameters.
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
      textures_.emplace(batch[i], std::make_shared<const LicTexture>(std::move(built[i])));
    textures_built_total += batch.size();
    missing = std::move(rest);
  }
  std::vector<std::shared_ptr<const LicTexture>> result;
  for (const LicTextureKey& key : keys) result.push_back(textures_.at(key));
  return result;
}

namespace {

// Two independent 64-bit hashes of a sequence of 32-bit words.
struct Fingerprint {
  uint64_t a = 0x243f6a8885a308d3ull, b = 0x13198a2e03707344ull;

  void add_words(const void* data, size_t bytes) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i + 8 <= bytes; i += 8) {
      uint64_t w;
      std::memcpy(&w, p + i, 8);
      a = mix64(a ^ w) + 0x9e3779b97f4a7c15ull;
      b = (b ^ mix64(w + 0xd1b54a32d192ed03ull)) * 0xff51afd7ed558ccdull;
    }
    for (size_t i = bytes & ~size_t(7); i < bytes; ++i) {
      a = mix64(a ^ p[i]);
      b = mix64(b + p[i] + 0x94d049bb133111ebull);
    }
    add_count(bytes);
  }
  void add_count(uint64_t n) {
    a = mix64(a ^ (n + 0x632be59bd9b4e019ull));
    b = mix64(b + n * 0x85ebca6bull);
  }
};

struct SurfaceKey {
  uint64_t hash_a, hash_b;
  size_t vertices, triangles;
  int level;
  int seeds, smoothing_passes, fill_passes;
  uint64_t seed;
  float umbilic_anisotropy, reliable_anisotropy;

  auto tied() const {
    return std::tie(hash_a, hash_b, vertices, triangles, level, seeds, smoothing_passes, fill_passes, seed,
                    umbilic_anisotropy, reliable_anisotropy);
  }
  bool operator<(const SurfaceKey& other) const { return tied() < other.tied(); }
};

SurfaceKey make_key(const TriangleMesh& control, int level, const OrientationOptions& orientation) {
  Fingerprint print;
  print.add_words(control.positions.data(), control.positions.size() * sizeof(Vec3f));
  print.add_words(control.triangles.data(), control.triangles.size() * sizeof(Vec3i));
  // Normals shape the curvature of a mesh used as given (level 0).
  if (level == 0) print.add_words(control.normals.data(), control.normals.size() * sizeof(Vec3f));
  return {print.a,
          print.b,
          control.positions.size(),
          control.triangles.size(),
          level,
          orientation.seeds,
          orientation.smoothing_passes,
          orientation.fill_passes,
          orientation.seed,
          orientation.umbilic_anisotropy,
          orientation.reliable_anisotropy};
}

struct SurfaceSlot {
  tbb::collaborative_once_flag once;
  std::shared_ptr<const PreparedSurface> surface;
  uint64_t last_use = 0;
};

class SurfaceCache {
 public:
  std::shared_ptr<const PreparedSurface> get(const std::shared_ptr<const RefinedSurface>& refined,
                                             const OrientationOptions& orientation, const SourceLocation& where) {
    const SurfaceKey key = make_key(*refined->control(), refined->level(), orientation);
    std::shared_ptr<SurfaceSlot> slot;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto found = slots_.find(key);
      if (found == slots_.end()) {
        ++misses_;
        found = slots_.emplace(key, std::make_shared<SurfaceSlot>()).first;
      } else {
        ++hits_;
      }
      slot = found->second;
      slot->last_use = ++clock_;
    }
    tbb::collaborative_call_once(slot->once, [&] {
      std::shared_ptr<const PreparedSurface> made;
      tbb::this_task_arena::isolate(
          [&] { made = std::make_shared<const PreparedSurface>(refined, orientation, where); });
      std::lock_guard<std::mutex> lock(mutex_);  // eviction reads slot->surface under the lock
      slot->surface = std::move(made);
    });
    std::lock_guard<std::mutex> lock(mutex_);
    evict_beyond_capacity(slot.get());
    return slot->surface;
  }

  SurfaceCacheStats stats() {
    std::lock_guard<std::mutex> lock(mutex_);
    return {hits_, misses_, textures_built_total.load(), slots_.size()};
  }

  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    slots_.clear();
    hits_ = misses_ = 0;
    textures_built_total = 0;
  }

 private:
  void evict_beyond_capacity(const SurfaceSlot* keep) {
    drop_least_recent_idle(slots_, kSurfaceCacheCapacity, keep, [](const SurfaceSlot& slot) -> const auto& { return slot.surface; });
  }

  std::mutex mutex_;
  std::map<SurfaceKey, std::shared_ptr<SurfaceSlot>> slots_;
  uint64_t clock_ = 0, hits_ = 0, misses_ = 0;
};

SurfaceCache& surface_cache() {
  static SurfaceCache cache;
  return cache;
}

}  // namespace

std::shared_ptr<const PreparedSurface> prepare_surface(const std::shared_ptr<const RefinedSurface>& refined,
                                                       const OrientationOptions& orientation,
                                                       const SourceLocation& where) {
  return surface_cache().get(refined, orientation, where);
}

std::shared_ptr<const PreparedSurface> prepare_surface(const TriangleMesh& control, int level,
                                                       const OrientationOptions& orientation,
                                                       const SourceLocation& where) {
  return prepare_surface(std::make_shared<const RefinedSurface>(std::make_shared<const TriangleMesh>(control), level, where),
                         orientation, where);
}

std::shared_ptr<const PreparedSurface> prepare_object_surface(const PreparedObject& object,
                                                              const OrientationOptions& orientation) {
  const SourceLocation where = object.desc ? object.desc->where : SourceLocation{};
  // A deforming object is prepared once, on its rest mesh (the paint lives in
  // object space on the surface, Lum & Ma 2001 §4), and shaded on whichever
  // shape this frame gives it: same triangles, same vertex order.
  if (object.paint_surface) return prepare_surface(object.paint_surface, orientation, where);
  LIMNER_CHECK(object.render_mesh, "watercolor: an object has no mesh to prepare");
  return prepare_surface(std::make_shared<const RefinedSurface>(object.render_mesh, 0, where), orientation, where);
}

SurfaceCacheStats surface_cache_stats() { return surface_cache().stats(); }

void clear_surface_cache() { surface_cache().clear(); }

}  // namespace limner
