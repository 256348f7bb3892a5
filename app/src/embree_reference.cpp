#include "embree_reference.h"

#include <embree3/rtcore.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace autoscan::app {

struct EmbreeReference::State {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

EmbreeReference::EmbreeReference(const sim::World& world) : state_(std::make_unique<State>()) {
  state_->device = rtcNewDevice("threads=1");
  if (state_->device == nullptr) throw std::runtime_error("Embree: cannot create a device");
  state_->scene = rtcNewScene(state_->device);
  const auto& bodies = world.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::TriangleMesh& m = bodies[b].mesh_W;
    RTCGeometry g = rtcNewGeometry(state_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(m.vertices[i][k]);
    }
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k) t[3 * i + k] = m.triangles[i][k];
    }
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(state_->scene, g, static_cast<unsigned>(b));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(state_->scene);
}

EmbreeReference::~EmbreeReference() {
  if (state_->scene) rtcReleaseScene(state_->scene);
  if (state_->device) rtcReleaseDevice(state_->device);
}

void EmbreeReference::Cast(const std::vector<sim::Ray>& rays,
                           std::vector<sim::RayHit>& hits) const {
  hits.resize(rays.size());
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    RTCRayHit rh{};
    const Eigen::Vector3f d = rays[i].to - rays[i].from;
    rh.ray.org_x = rays[i].from.x();
    rh.ray.org_y = rays[i].from.y();
    rh.ray.org_z = rays[i].from.z();
    rh.ray.dir_x = d.x();
    rh.ray.dir_y = d.y();
    rh.ray.dir_z = d.z();
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = 1.0f;  // the segment: fractions along from -> to
    rh.ray.mask = std::numeric_limits<unsigned>::max();
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(state_->scene, &context, &rh);
    sim::RayHit& h = hits[i];
    h = sim::RayHit{};
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
      h.fraction = rh.ray.tfar;
      h.body = static_cast<int>(rh.hit.geomID);
      h.normal = Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
    }
  }
}

}  // namespace autoscan::app
