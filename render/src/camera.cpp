#include <cmath>

#include "autoscan/render/scene.h"

namespace autoscan::render {

Eigen::Matrix4f Camera::ViewProjection() const {
  // View: right-handed look-at (camera looks along -z of its frame).
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(eye);
  view(1, 3) = -u.dot(eye);
  view(2, 3) = f.dot(eye);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  Eigen::Matrix4f proj = Eigen::Matrix4f::Zero();
  if (orthographic) {
    const float h = 0.5f * ortho_height, w = h * aspect;
    proj(0, 0) = 1.0f / w;
    proj(1, 1) = 1.0f / h;
    proj(2, 2) = -2.0f / (far_plane - near_plane);
    proj(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
    proj(3, 3) = 1.0f;
  } else {
    const float t = 1.0f / std::tan(0.5f * fov_y);
    proj(0, 0) = t / aspect;
    proj(1, 1) = t;
    proj(2, 2) = -(far_plane + near_plane) / (far_plane - near_plane);
    proj(2, 3) = -2.0f * far_plane * near_plane / (far_plane - near_plane);
    proj(3, 2) = -1.0f;
  }
  return proj * view;
}

Eigen::Vector3f Camera::Project(const Eigen::Vector3f& p_W) const {
  const Eigen::Vector4f clip = ViewProjection() * p_W.homogeneous();
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1.0f) * 0.5f * static_cast<float>(width),
          (1.0f - ndc.y()) * 0.5f * static_cast<float>(height), clip.w()};
}

}  // namespace autoscan::render
