#include "camanim/render/ray_tracer.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "camanim/base/errors.hpp"
#include "camanim/render/surface.hpp"

namespace camanim::render {

namespace {

// Per-geometry data the alpha filter needs.
struct FilterData {
  const SceneGeometry* geometry;
  const MeshPrimitive* primitive;
  const Material* material;
};

// Accepts or rejects one candidate hit of an alpha-tested or blended surface.
void alpha_filter(const RTCFilterFunctionNArguments* args) {
  const auto* data = static_cast<const FilterData*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned triangle = RTCHitN_primID(args->hit, args->N, i);
    const glm::vec2 barycentric(RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i));
    const float alpha = surface_alpha(*data->geometry, *data->material, *data->primitive, triangle, barycentric);
    bool keep = true;
    if (data->material->alpha_mode == AlphaMode::mask) {
      keep = alpha >= data->material->alpha_cutoff;
    } else {
      // Stochastic transparency, keyed on the ray and the hit so that it is reproducible.
      const float threshold = hash_to_unit(RTCRayN_org_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                                           RTCRayN_dir_x(args->ray, args->N, i), triangle);
      keep = threshold < alpha;
    }
    if (!keep) args->valid[i] = 0;
  }
}

void set_time_steps(RTCGeometry instance, const std::vector<TransformStep>& steps) {
  rtcSetGeometryTimeStepCount(instance, static_cast<unsigned>(steps.size()));
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const TransformStep& step = steps[k];
    RTCQuaternionDecomposition qd;
    rtcInitQuaternionDecomposition(&qd);
    rtcQuaternionDecompositionSetScale(&qd, step.scale_shear[0][0], step.scale_shear[1][1], step.scale_shear[2][2]);
    rtcQuaternionDecompositionSetSkew(&qd, step.scale_shear[1][0], step.scale_shear[2][0], step.scale_shear[2][1]);
    rtcQuaternionDecompositionSetQuaternion(&qd, step.rotation.w, step.rotation.x, step.rotation.y, step.rotation.z);
    rtcQuaternionDecompositionSetTranslation(&qd, step.translation.x, step.translation.y, step.translation.z);
    rtcSetGeometryTransformQuaternion(instance, static_cast<unsigned>(k), &qd);
  }
}

RTCRayHit make_rayhit(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar, float time) {
  RTCRayHit rayhit{};
  rayhit.ray.org_x = origin.x;
  rayhit.ray.org_y = origin.y;
  rayhit.ray.org_z = origin.z;
  rayhit.ray.dir_x = direction.x;
  rayhit.ray.dir_y = direction.y;
  rayhit.ray.dir_z = direction.z;
  rayhit.ray.tnear = tnear;
  rayhit.ray.tfar = tfar;
  rayhit.ray.time = time;
  rayhit.ray.mask = 0xffffffffu;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rayhit;
}

}  // namespace

struct RayTracer::Impl {
  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::vector<RTCScene> mesh_scenes;  // per mesh; null when flattened
  std::vector<HitTarget> top_targets;  // by top-level geomID; primitive -1 for instance geometries
  std::vector<std::pair<int, unsigned>> movable;  // (instance, top-level geomID) of each movable instance
  std::vector<std::unique_ptr<FilterData>> filter_data;
  std::mutex error_mutex;
  std::string first_error;

  ~Impl() {
    for (RTCScene scene : mesh_scenes)
      if (scene) rtcReleaseScene(scene);
    if (top) rtcReleaseScene(top);
    if (device) rtcReleaseDevice(device);
  }

  static void on_error(void* user, RTCError code, const char* message) {
    auto* self = static_cast<Impl*>(user);
    const std::lock_guard lock(self->error_mutex);
    if (self->first_error.empty())
      self->first_error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : "");
  }

  void check(const char* stage) {
    const std::lock_guard lock(error_mutex);
    if (!first_error.empty()) throw InternalError(std::string(stage) + ": " + first_error);
  }

  // One triangle geometry for a primitive, world space when a transform is given.
  RTCGeometry make_triangles(const SceneGeometry& geometry, const MeshPrimitive& primitive,
                             const glm::mat4* world_from_object) {
    RTCGeometry mesh = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree-allocated buffers carry the padding Embree needs after the last vertex.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), primitive.positions.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), primitive.triangle_count()));
    if (!vertices || !indices) {
      rtcReleaseGeometry(mesh);
      check("allocating geometry");
      throw InternalError("Embree could not allocate geometry buffers");
    }
    for (std::size_t v = 0; v < primitive.positions.size(); ++v) {
      glm::vec3 p = primitive.positions[v];
      if (world_from_object) p = glm::vec3(*world_from_object * glm::vec4(p, 1.0f));
      vertices[3 * v + 0] = p.x;
      vertices[3 * v + 1] = p.y;
      vertices[3 * v + 2] = p.z;
    }
    std::copy(primitive.indices.begin(), primitive.indices.end(), indices);
    const Material& material = geometry.material_of(primitive);
    if (material.alpha_mode != AlphaMode::opaque) {
      filter_data.push_back(std::make_unique<FilterData>(FilterData{&geometry, &primitive, &material}));
      rtcSetGeometryUserData(mesh, filter_data.back().get());
      rtcSetGeometryIntersectFilterFunction(mesh, alpha_filter);
      rtcSetGeometryOccludedFilterFunction(mesh, alpha_filter);
    }
    rtcCommitGeometry(mesh);
    return mesh;
  }
};

RayTracer::RayTracer(const SceneGeometry& geometry) : impl_(std::make_unique<Impl>()), geometry_(&geometry) {
  const auto start = std::chrono::steady_clock::now();
  const Scene& scene = geometry.scene();
  impl_->device = rtcNewDevice("verbose=0");
  if (!impl_->device) throw InternalError("Embree: cannot create a device (error " +
                                          std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(impl_->device, &Impl::on_error, impl_.get());
  impl_->top = rtcNewScene(impl_->device);
  // Robust (watertight) triangle tests: without them about 1 ray in 200,000 slips
  // through the shared edge of two triangles (found against Cycles on 2CylinderEngine).
  rtcSetSceneFlags(impl_->top, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->top, RTC_BUILD_QUALITY_HIGH);
  if (geometry.has_movable_instances()) {
    // Rebuilt every frame: a faster build of the (small) top level over the best one.
    rtcSetSceneFlags(impl_->top, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(impl_->top, RTC_BUILD_QUALITY_MEDIUM);
  }

  impl_->mesh_scenes.assign(scene.meshes.size(), nullptr);
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    if (!geometry.is_instanced(static_cast<int>(m))) continue;
    RTCScene mesh_scene = rtcNewScene(impl_->device);
    rtcSetSceneFlags(mesh_scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(mesh_scene, RTC_BUILD_QUALITY_HIGH);
    for (std::size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
      const MeshPrimitive& primitive = scene.meshes[m].primitives[p];
      RTCGeometry triangles = impl_->make_triangles(geometry, primitive, nullptr);
      rtcAttachGeometryByID(mesh_scene, triangles, static_cast<unsigned>(p));
      rtcReleaseGeometry(triangles);
      stats_.triangles += primitive.triangle_count();
    }
    rtcCommitScene(mesh_scene);
    impl_->check("building a mesh BVH");
    impl_->mesh_scenes[m] = mesh_scene;
    ++stats_.instanced_meshes;
  }

  for (std::size_t i = 0; i < geometry.instances().size(); ++i) {
    const InstanceShading& instance = geometry.instances()[i];
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(instance.mesh)];
    if (instance.flattened) {
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        RTCGeometry triangles = impl_->make_triangles(geometry, mesh.primitives[p], &instance.world_from_object);
        const unsigned id = rtcAttachGeometry(impl_->top, triangles);
        rtcReleaseGeometry(triangles);
        if (impl_->top_targets.size() <= id) impl_->top_targets.resize(id + 1);
        impl_->top_targets[id] = {static_cast<int>(i), static_cast<int>(p)};
        stats_.triangles += mesh.primitives[p].triangle_count();
      }
    } else {
      RTCGeometry instance_geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_INSTANCE);
      rtcSetGeometryInstancedScene(instance_geometry, impl_->mesh_scenes[static_cast<std::size_t>(instance.mesh)]);
      if (instance.movable) {
        set_time_steps(instance_geometry, geometry.motion(static_cast<int>(i)));
      } else {
        rtcSetGeometryTransform(instance_geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR,
                                &instance.world_from_object[0][0]);
      }
      rtcCommitGeometry(instance_geometry);
      const unsigned id = rtcAttachGeometry(impl_->top, instance_geometry);
      if (instance.movable) impl_->movable.emplace_back(static_cast<int>(i), id);
      rtcReleaseGeometry(instance_geometry);
      if (impl_->top_targets.size() <= id) impl_->top_targets.resize(id + 1);
      impl_->top_targets[id] = {static_cast<int>(i), -1};
    }
    for (const MeshPrimitive& primitive : mesh.primitives) stats_.instanced_triangles += primitive.triangle_count();
  }
  rtcCommitScene(impl_->top);
  impl_->check("building the scene BVH");
  stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

RayTracer::~RayTracer() = default;

MotionUpdateStats RayTracer::update_motion() {
  const auto start = std::chrono::steady_clock::now();
  MotionUpdateStats stats;
  if (impl_->movable.empty()) return stats;
  for (const auto& [instance, id] : impl_->movable) {
    RTCGeometry instance_geometry = rtcGetGeometry(impl_->top, id);
    const std::vector<TransformStep>& steps = geometry_->motion(instance);
    set_time_steps(instance_geometry, steps);
    rtcCommitGeometry(instance_geometry);
    ++stats.instances;
    stats.time_steps += steps.size();
  }
  rtcCommitScene(impl_->top);
  impl_->check("moving the animated instances");
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

bool RayTracer::intersect(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar,
                          TraceHit& hit, float time) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayhit = make_rayhit(origin, direction, tnear, tfar, time);
  rtcIntersect1(impl_->top, &context, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rayhit.ray.tfar;
  hit.barycentric = {rayhit.hit.u, rayhit.hit.v};
  hit.triangle = rayhit.hit.primID;
  hit.time = time;
  if (rayhit.hit.instID[0] != RTC_INVALID_GEOMETRY_ID) {
    hit.target = {impl_->top_targets[rayhit.hit.instID[0]].instance, static_cast<int>(rayhit.hit.geomID)};
  } else {
    hit.target = impl_->top_targets[rayhit.hit.geomID];
  }
  return true;
}

bool RayTracer::occluded(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar, float time) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = make_rayhit(origin, direction, tnear, tfar, time).ray;
  rtcOccluded1(impl_->top, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

void RayTracer::intersect_packet(const RayPacket& rays, HitPacket& hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[kPacketSize];
  for (int i = 0; i < kPacketSize; ++i) {
    const auto k = static_cast<std::size_t>(i);
    valid[i] = rays.valid[k];
    packet.ray.org_x[i] = rays.org_x[k];
    packet.ray.org_y[i] = rays.org_y[k];
    packet.ray.org_z[i] = rays.org_z[k];
    packet.ray.dir_x[i] = rays.dir_x[k];
    packet.ray.dir_y[i] = rays.dir_y[k];
    packet.ray.dir_z[i] = rays.dir_z[k];
    packet.ray.tnear[i] = 0.0f;
    packet.ray.tfar[i] = rays.tfar[k];
    packet.ray.time[i] = rays.time[k];
    packet.ray.mask[i] = 0xffffffffu;
    packet.ray.id[i] = static_cast<unsigned>(i);
    packet.ray.flags[i] = 0;
    packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, impl_->top, &context, &packet);
  for (int i = 0; i < kPacketSize; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID || valid[i] == 0) {
      hits.instance[k] = -1;
      continue;
    }
    hits.t[k] = packet.ray.tfar[i];
    hits.b1[k] = packet.hit.u[i];
    hits.b2[k] = packet.hit.v[i];
    hits.triangle[k] = packet.hit.primID[i];
    hits.time[k] = rays.time[k];
    glm::vec3 normal(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]);
    if (packet.hit.instID[0][i] != RTC_INVALID_GEOMETRY_ID) {
      const int instance = impl_->top_targets[packet.hit.instID[0][i]].instance;
      hits.instance[k] = instance;
      hits.primitive[k] = static_cast<int>(packet.hit.geomID[i]);
      normal = geometry_->transform_at(instance, rays.time[k]).normal_from_object * normal;
    } else {
      const HitTarget& target = impl_->top_targets[packet.hit.geomID[i]];
      hits.instance[k] = target.instance;
      hits.primitive[k] = target.primitive;
    }
    hits.world_normal[k] = normal;
  }
}

void RayTracer::occluded_packet(const RayPacket& rays, std::array<bool, kPacketSize>& blocked) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // No RTC_INTERSECT_CONTEXT_FLAG_COHERENT here: with it, Embree 3.13.5's rtcOccluded16
  // never returned on the colonnade's shadow packets (robust mode, instances, AVX-512).
  alignas(64) RTCRay16 packet;
  alignas(64) int valid[kPacketSize];
  for (int i = 0; i < kPacketSize; ++i) {
    const auto k = static_cast<std::size_t>(i);
    valid[i] = rays.valid[k];
    packet.org_x[i] = rays.org_x[k];
    packet.org_y[i] = rays.org_y[k];
    packet.org_z[i] = rays.org_z[k];
    packet.dir_x[i] = rays.dir_x[k];
    packet.dir_y[i] = rays.dir_y[k];
    packet.dir_z[i] = rays.dir_z[k];
    packet.tnear[i] = 0.0f;
    packet.tfar[i] = rays.tfar[k];
    packet.time[i] = rays.time[k];
    packet.mask[i] = 0xffffffffu;
    packet.id[i] = static_cast<unsigned>(i);
    packet.flags[i] = 0;
  }
  rtcOccluded16(valid, impl_->top, &context, &packet);
  for (int i = 0; i < kPacketSize; ++i) blocked[static_cast<std::size_t>(i)] = valid[i] != 0 && packet.tfar[i] < 0.0f;
}

}  // namespace camanim::render
