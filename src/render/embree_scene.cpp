#include "render/embree_scene.h"

#include "core/check.h"
#include "core/check.h"
#include "core/error.h"
#include "core/stop_request.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace limner {

namespace {

// Embree calls the error function on the thread whose call failed. Devices
// are told apart by serial number: a later device at a freed one's address
// must not inherit its errors.
struct PendingError {
  uint64_t device_serial;
  std::string message;
};
std::atomic<uint64_t> next_device_serial{1};
thread_local std::vector<PendingError> pending_errors;

// A BVH build of a large mesh takes seconds: Embree asks this between build
// steps, and false cancels the build (a signal asked limner to stop).
bool continue_unless_stopped(void*, double) { return !stop_requested(); }

// Commits `scene` with the stop request polled during the build.
void commit_scene(RTCScene scene, const EmbreeDevice& device) {
  rtcSetSceneProgressMonitorFunction(scene, continue_unless_stopped, nullptr);
  rtcCommitScene(scene);
  if (stop_requested()) {
    try {
      device.check();  // takes the cancelled build's error: the stop is what to report
    } catch (const Error&) {
    }
    throw StopRequested();
  }
  device.check();
}

}  // namespace

// Embree calls this from C code, so it must not throw: the message is kept
// and check() raises it on our side.
void EmbreeDevice::on_error(void* device, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  const auto* self = static_cast<const EmbreeDevice*>(device);
  for (const PendingError& pending : pending_errors)
    if (pending.device_serial == self->serial_) return;  // the first error is the one to report
  pending_errors.push_back({self->serial_, "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "")});
}

void EmbreeDevice::check() const {
  for (auto pending = pending_errors.begin(); pending != pending_errors.end(); ++pending) {
    if (pending->device_serial != serial_) continue;
    const std::string message = std::move(pending->message);
    pending_errors.erase(pending);
    throw_render_error(message);
  }
}

EmbreeDevice::EmbreeDevice() : serial_(next_device_serial++) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw_render_error("cannot create an Embree device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(device_, on_error, this);
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

std::shared_ptr<EmbreeDevice> shared_embree_device() {
  static std::mutex mutex;
  static std::shared_ptr<EmbreeDevice> device;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!device) device = std::make_shared<EmbreeDevice>();
  return device;
}

namespace {

void copy_positions(const TriangleMesh& mesh, float* vertices) {
  for (size_t i = 0; i < mesh.positions.size(); ++i) std::memcpy(vertices + 3 * i, mesh.positions[i].data(), 3 * sizeof(float));
}

}  // namespace

EmbreeMeshScene::EmbreeMeshScene(std::shared_ptr<EmbreeDevice> device, const TriangleMesh& mesh, MeshMotion motion)
    : device_(std::move(device)), motion_(motion), vertices_(mesh.positions.size()), triangles_(mesh.triangles.size()) {
  scene_ = rtcNewScene(device_->get());
  const bool deforming = motion == MeshMotion::Deforming;
  if (deforming) rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(scene_, deforming ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(device_->get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  if (deforming) rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_REFIT);
  // New (Embree-owned) buffers are padded as Embree's SIMD loads require.
  copy_positions(mesh, static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                    3 * sizeof(float), mesh.positions.size())));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = unsigned(mesh.triangles[i][k]);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  if (deforming) geometry_ = geometry;  // the scene holds it too; our reference goes in the destructor
  else rtcReleaseGeometry(geometry);
  try {
    commit_scene(scene_, *device_);
  } catch (...) {
    // No destructor runs for a constructor that throws.
    if (geometry_) rtcReleaseGeometry(geometry_);
    rtcReleaseScene(scene_);
    throw;
  }
}

void EmbreeMeshScene::refit(const TriangleMesh& pose) {
  LIMNER_CHECK(motion_ == MeshMotion::Deforming && pose.positions.size() == vertices_ && pose.triangles.size() == triangles_,
               "an Embree BVH was refitted to a mesh of other triangles, or built as rigid");
  copy_positions(pose, static_cast<float*>(rtcGetGeometryBufferData(geometry_, RTC_BUFFER_TYPE_VERTEX, 0)));
  rtcUpdateGeometryBuffer(geometry_, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(geometry_);
  commit_scene(scene_, *device_);
}

EmbreeMeshScene::~EmbreeMeshScene() {
  if (geometry_) rtcReleaseGeometry(geometry_);
  if (scene_) rtcReleaseScene(scene_);
}

EmbreeScene::EmbreeScene(std::shared_ptr<EmbreeDevice> device) : device_(std::move(device)) {
  top_ = rtcNewScene(device_->get());
}

EmbreeScene::~EmbreeScene() {
  if (top_) rtcReleaseScene(top_);
}

unsigned EmbreeScene::add_mesh(const TriangleMesh& mesh) {
  return add_mesh(std::make_shared<const EmbreeMeshScene>(device_, mesh));
}

unsigned EmbreeScene::add_mesh(std::shared_ptr<const EmbreeMeshScene> mesh) {
  LIMNER_CHECK(mesh && mesh->device() == device_, "an Embree mesh scene was added to a scene of another device");
  mesh_scenes_.push_back(std::move(mesh));
  return unsigned(mesh_scenes_.size() - 1);
}

unsigned EmbreeScene::add_instance(unsigned mesh_id, const Mat4f& object_to_world) {
  RTCGeometry instance = rtcNewGeometry(device_->get(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(instance, mesh_scenes_.at(mesh_id)->get());
  rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, object_to_world.data());
  rtcCommitGeometry(instance);
  const unsigned id = instance_count_++;
  rtcAttachGeometryByID(top_, instance, id);
  rtcReleaseGeometry(instance);
  return id;
}

void EmbreeScene::commit() {
  commit_scene(top_, *device_);
}

RayHit EmbreeScene::intersect(const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query;
  query.ray.org_x = origin.x();
  query.ray.org_y = origin.y();
  query.ray.org_z = origin.z();
  query.ray.dir_x = direction.x();
  query.ray.dir_y = direction.y();
  query.ray.dir_z = direction.z();
  query.ray.tnear = t_near;
  query.ray.tfar = t_far;
  query.ray.time = 0.0f;
  query.ray.mask = 0xffffffffu;
  query.ray.id = 0;
  query.ray.flags = 0;
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(top_, &context, &query);
  RayHit result;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return result;
  result.hit = true;
  result.t = query.ray.tfar;
  result.instance = query.hit.instID[0];
  result.triangle = query.hit.primID;
  result.barycentric = Vec2f(query.hit.u, query.hit.v);
  return result;
}

bool EmbreeScene::occluded(const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = origin.x();
  ray.org_y = origin.y();
  ray.org_z = origin.z();
  ray.dir_x = direction.x();
  ray.dir_y = direction.y();
  ray.dir_z = direction.z();
  ray.tnear = t_near;
  ray.tfar = t_far;
  ray.time = 0.0f;
  ray.mask = 0xffffffffu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(top_, &context, &ray);
  return ray.tfar < 0.0f;
}

namespace {

// Embree's packet types and calls by width.
template <int N> struct Packet;
template <> struct Packet<4> {
  using RayHit = RTCRayHit4;
  using Ray = RTCRay4;
  static void intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, RayHit* query) { rtcIntersect4(valid, scene, context, query); }
  static void occluded(const int* valid, RTCScene scene, RTCIntersectContext* context, Ray* query) { rtcOccluded4(valid, scene, context, query); }
};
template <> struct Packet<8> {
  using RayHit = RTCRayHit8;
  using Ray = RTCRay8;
  static void intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, RayHit* query) { rtcIntersect8(valid, scene, context, query); }
  static void occluded(const int* valid, RTCScene scene, RTCIntersectContext* context, Ray* query) { rtcOccluded8(valid, scene, context, query); }
};
template <> struct Packet<16> {
  using RayHit = RTCRayHit16;
  using Ray = RTCRay16;
  static void intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, RayHit* query) { rtcIntersect16(valid, scene, context, query); }
  static void occluded(const int* valid, RTCScene scene, RTCIntersectContext* context, Ray* query) { rtcOccluded16(valid, scene, context, query); }
};

// Lane k of a packet's ray from `query`; lanes past the batch's end are switched off in `valid`.
template <typename PacketRay>
void set_lane(PacketRay& ray, int k, const RayQuery& query) {
  ray.org_x[k] = query.origin.x();
  ray.org_y[k] = query.origin.y();
  ray.org_z[k] = query.origin.z();
  ray.dir_x[k] = query.direction.x();
  ray.dir_y[k] = query.direction.y();
  ray.dir_z[k] = query.direction.z();
  ray.tnear[k] = query.t_near;
  ray.tfar[k] = query.t_far;
  ray.time[k] = 0.0f;
  ray.mask[k] = 0xffffffffu;
  ray.id[k] = unsigned(k);
  ray.flags[k] = 0;
}

// The packets are traced without RTC_INTERSECT_CONTEXT_FLAG_COHERENT: with
// it, Debian's Embree 3.13.5 never returned from an rtcOccluded16 of the
// painterly still life's shadow rays (once the demo had been rendered in the
// same process).
template <int N>
void intersect_in_packets(RTCScene scene, std::span<const RayQuery> rays, std::span<RayHit> hits) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) typename Packet<N>::RayHit query;
  alignas(64) int valid[N];
  for (size_t first = 0; first < rays.size(); first += N) {
    const int lanes = int(std::min<size_t>(N, rays.size() - first));
    for (int k = 0; k < N; ++k) {
      valid[k] = k < lanes ? -1 : 0;
      set_lane(query.ray, k, rays[first + size_t(std::min(k, lanes - 1))]);
      query.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      query.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    Packet<N>::intersect(valid, scene, &context, &query);
    for (int k = 0; k < lanes; ++k) {
      RayHit& result = hits[first + size_t(k)];
      result = RayHit{};
      if (query.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
      result.hit = true;
      result.t = query.ray.tfar[k];
      result.instance = query.hit.instID[0][k];
      result.triangle = query.hit.primID[k];
      result.barycentric = Vec2f(query.hit.u[k], query.hit.v[k]);
    }
  }
}

template <int N>
void occluded_in_packets(RTCScene scene, std::span<const RayQuery> rays, std::span<uint8_t> occluded) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) typename Packet<N>::Ray query;
  alignas(64) int valid[N];
  for (size_t first = 0; first < rays.size(); first += N) {
    const int lanes = int(std::min<size_t>(N, rays.size() - first));
    for (int k = 0; k < N; ++k) {
      valid[k] = k < lanes ? -1 : 0;
      set_lane(query, k, rays[first + size_t(std::min(k, lanes - 1))]);
    }
    Packet<N>::occluded(valid, scene, &context, &query);
    for (int k = 0; k < lanes; ++k) occluded[first + size_t(k)] = query.tfar[k] < 0.0f ? 1 : 0;
  }
}

void check_batch(size_t rays, size_t results, int width) {
  LIMNER_CHECK(results >= rays, "a ray batch has fewer results than rays");
  LIMNER_CHECK(width == 1 || width == 4 || width == 8 || width == 16,
               "ray packets are 1, 4, 8 or 16 wide, not " + std::to_string(width));
}

}  // namespace

void EmbreeScene::intersect_packets(std::span<const RayQuery> rays, std::span<RayHit> hits, int width) const {
  check_batch(rays.size(), hits.size(), width);
  switch (width) {
    case 4: intersect_in_packets<4>(top_, rays, hits); return;
    case 8: intersect_in_packets<8>(top_, rays, hits); return;
    case 16: intersect_in_packets<16>(top_, rays, hits); return;
    default:
      for (size_t i = 0; i < rays.size(); ++i) hits[i] = intersect(rays[i].origin, rays[i].direction, rays[i].t_near, rays[i].t_far);
  }
}

void EmbreeScene::occluded_packets(std::span<const RayQuery> rays, std::span<uint8_t> occluded, int width) const {
  check_batch(rays.size(), occluded.size(), width);
  switch (width) {
    case 4: occluded_in_packets<4>(top_, rays, occluded); return;
    case 8: occluded_in_packets<8>(top_, rays, occluded); return;
    case 16: occluded_in_packets<16>(top_, rays, occluded); return;
    default:
      for (size_t i = 0; i < rays.size(); ++i)
        occluded[i] = this->occluded(rays[i].origin, rays[i].direction, rays[i].t_near, rays[i].t_far) ? 1 : 0;
  }
}

int EmbreeScene::native_packet_width() const {
  RTCDevice device = device_->get();
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return 16;
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return 8;
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) return 4;
  return 1;
}

}  // namespace limner
