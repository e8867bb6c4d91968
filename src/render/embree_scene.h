// RAII wrappers around Embree 3's device and scenes, in the manner of Embree's
// tutorials: one error callback registered when the device is made; one scene
// per distinct mesh, instanced once per object into the top-level scene.
#pragma once

#include "core/math.h"
#include "geometry/triangle_mesh.h"

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

namespace limner {

class EmbreeDevice {
 public:
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;
  RTCDevice get() const { return device_; }
  // Throws a RenderFailure for the first error Embree reported to this thread
  // since its last check. Errors are kept per thread, as Embree's own
  // rtcGetDeviceError keeps them, so a render on one thread never raises the
  // error of a build on another that shares the device.
  void check() const;

 private:
  static void on_error(void* device, RTCError code, const char* message);
  uint64_t serial_;
  RTCDevice device_ = nullptr;
};

// The process's Embree device: Embree wants one per application, and making
// one starts threads and costs time that every re-render would pay again.
std::shared_ptr<EmbreeDevice> shared_embree_device();

// How a mesh's BVH is built: once, at high quality (a rigid mesh), or so
// that a new pose of the same triangles refits it in place (a skinned or
// morphing mesh: Embree's dynamic scene with RTC_BUILD_QUALITY_REFIT, which
// keeps the tree and recomputes its boxes instead of building a new one).
enum class MeshMotion { Rigid, Deforming };

// One mesh's acceleration structure (a BVH in object space), built once and
// shared by every top-level scene that instances it.
class EmbreeMeshScene {
 public:
  EmbreeMeshScene(std::shared_ptr<EmbreeDevice> device, const TriangleMesh& mesh, MeshMotion motion = MeshMotion::Rigid);
  ~EmbreeMeshScene();
  EmbreeMeshScene(const EmbreeMeshScene&) = delete;
  EmbreeMeshScene& operator=(const EmbreeMeshScene&) = delete;
  RTCScene get() const { return scene_; }
  const std::shared_ptr<EmbreeDevice>& device() const { return device_; }
  MeshMotion motion() const { return motion_; }

  // A Deforming mesh's new pose: `pose` has the triangles of the mesh this
  // was built for (same counts; a RenderFailure otherwise). Its vertices
  // replace the old ones and the BVH is refitted. Not while any scene traces it.
  void refit(const TriangleMesh& pose);

 private:
  std::shared_ptr<EmbreeDevice> device_;
  RTCScene scene_ = nullptr;
  RTCGeometry geometry_ = nullptr;  // held for refit (Deforming only)
  MeshMotion motion_ = MeshMotion::Rigid;
  size_t vertices_ = 0, triangles_ = 0;
};

struct RayHit {
  bool hit = false;
  float t = 0.0f;
  unsigned instance = 0;   // object index
  unsigned triangle = 0;
  Vec2f barycentric = Vec2f::Zero();
};

// One ray of a batch (EmbreeScene::intersect_packets / occluded_packets).
struct RayQuery {
  Vec3f origin = Vec3f::Zero();
  Vec3f direction = Vec3f::UnitZ();
  float t_near = 0.0f;
  float t_far = 0.0f;
};

// The ray packet widths Embree traces: 1 (one ray at a time) or 4, 8, 16.
inline constexpr int kRayPacketWidths[] = {1, 4, 8, 16};

class EmbreeScene {
 public:
  explicit EmbreeScene(std::shared_ptr<EmbreeDevice> device);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Adds a mesh (object space) and returns its id for add_instance.
  unsigned add_mesh(const TriangleMesh& mesh);
  // The same for a mesh already built (it must belong to this scene's device).
  unsigned add_mesh(std::shared_ptr<const EmbreeMeshScene> mesh);
  // Instances mesh `mesh_id` with `object_to_world`; instance ids are 0, 1, 2… in call order.
  unsigned add_instance(unsigned mesh_id, const Mat4f& object_to_world);
  void commit();

  RayHit intersect(const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) const;
  bool occluded(const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) const;

  // The same queries for many rays, traced `width` at a time as one Embree
  // packet (rtcIntersect4/8/16, rtcOccluded4/8/16; width 1: intersect() and
  // occluded() per ray). Rays next to each other in `rays` should be
  // coherent (neighbouring camera samples, or their shadow rays toward one
  // light): a packet shares its BVH traversal. hits[i] / occluded[i] is what
  // intersect() / occluded() gives for rays[i] (a test checks it bit for bit).
  void intersect_packets(std::span<const RayQuery> rays, std::span<RayHit> hits, int width) const;
  void occluded_packets(std::span<const RayQuery> rays, std::span<uint8_t> occluded, int width) const;
  // The widest packet this CPU and Embree build trace natively (16 with
  // AVX-512, 8 with AVX, else 4, else 1).
  int native_packet_width() const;

 private:
  std::shared_ptr<EmbreeDevice> device_;
  RTCScene top_ = nullptr;
  std::vector<std::shared_ptr<const EmbreeMeshScene>> mesh_scenes_;
  unsigned instance_count_ = 0;
};

}  // namespace limner
