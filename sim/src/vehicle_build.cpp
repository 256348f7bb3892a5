#include "vehicle_build.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/world.h"

namespace autoscan::sim::detail {
namespace {

// Orthonormal frame whose z axis is `z`, x as close to `x_hint` as possible.
Eigen::Matrix3d FrameWithZ(const Eigen::Vector3d& z, const Eigen::Vector3d& x_hint) {
  Eigen::Vector3d x = x_hint - x_hint.dot(z) * z;
  if (x.norm() < 1e-6) x = z.unitOrthogonal();
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace

std::set<std::string> WheelSubtreeLinks(const RobotModel& model,
                                        const std::vector<const Joint*>& wheel_joints) {
  std::set<std::string> links;
  for (const Joint* j : wheel_joints) {
    std::vector<std::string> stack = {j->child};
    while (!stack.empty()) {
      const std::string l = stack.back();
      stack.pop_back();
      if (!links.insert(l).second) continue;
      for (const Joint& c : model.joints) {
        if (c.parent == l) stack.push_back(c.child);
      }
    }
  }
  return links;
}

ChassisMass ComputeChassisMass(const RobotModel& model, const std::set<std::string>& wheel_links,
                               const std::vector<Inertial>& extra) {
  std::vector<Inertial> parts;  // each in the root frame
  for (const Link& l : model.links) {
    if (wheel_links.count(l.name) || !l.inertial) continue;
    Inertial in_root = *l.inertial;
    in_root.X_LI = model.LinkPoseInRoot(l.name) * l.inertial->X_LI;
    parts.push_back(in_root);
  }
  ChassisMass out;
  for (const Inertial& p : parts) out.mass += p.mass;
  if (!(out.mass > 0.0)) {
    throw InputError(model.source_file +
                     ": the chassis links have no mass; add <inertial><mass value=...> to '" +
                     model.root_link + "'");
  }
  parts.insert(parts.end(), extra.begin(), extra.end());
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  out.mass = 0.0;
  for (const Inertial& p : parts) {
    out.mass += p.mass;
    first_moment += p.mass * p.X_LI.translation();
  }
  const Eigen::Vector3d com = first_moment / out.mass;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const Inertial& p : parts) {
    const Eigen::Matrix3d R = p.X_LI.linear();
    const Eigen::Vector3d d = p.X_LI.translation() - com;
    inertia += R * p.inertia * R.transpose() +
               p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  // A floor on the moments keeps a chassis of point masses simulable.
  out.principal = eig.eigenvalues().cwiseMax(1e-4 * out.mass);
  out.X_RP.linear() = axes;
  out.X_RP.translation() = com;
  return out;
}

WheelInfo DescribeWheel(const RobotModel& model, const Joint& joint, Eigen::Isometry3d& X_RW,
                        double& sign) {
  const std::string& src = model.source_file;
  const Link* link = model.FindLink(joint.child);
  WheelInfo info;
  info.joint = joint.name;
  info.link = joint.child;
  if (link == nullptr || link->collisions.empty()) {
    throw InputError(src + ": wheel joint '" + joint.name + "': link '" + joint.child +
                     "' needs a <collision> cylinder (the tyre) to roll on");
  }
  const Geometry& g = link->collisions.front().geometry;
  if (g.type == Geometry::Type::kCylinder) {
    info.radius = g.radius;
    info.width = g.length;
  } else if (g.type == Geometry::Type::kSphere) {
    info.radius = g.radius;
    info.width = g.radius;
  } else {
    throw InputError(src + ": wheel link '" + joint.child +
                     "': the first <collision> must be a cylinder (or sphere) for the tyre");
  }
  if (!link->inertial || !(link->inertial->mass > 0)) {
    throw InputError(src + ": wheel link '" + joint.child + "' needs an <inertial> with mass > 0");
  }
  info.mass = link->inertial->mass;
  const Eigen::Isometry3d X_RJ = model.LinkPoseInRoot(joint.child);
  const Eigen::Vector3d axis_R = X_RJ.linear() * joint.axis;
  if (std::abs(axis_R.y()) < 0.9) {
    throw InputError(
        src + ": wheel joint '" + joint.name +
        "': axis must point across the robot (along y of the root link) for skid steer");
  }
  info.p_RC = X_RJ.translation();
  info.left = info.p_RC.y() > 0;
  X_RW = Eigen::Isometry3d::Identity();
  X_RW.linear() = FrameWithZ(axis_R.normalized(), Eigen::Vector3d::UnitX());
  X_RW.translation() = info.p_RC;
  // A wheel spinning by w about its axis a rolls its centre at w r (a x z_up): forward when a
  // points along +y.
  sign = axis_R.y() > 0 ? 1.0 : -1.0;
  return info;
}

Eigen::Isometry3d PlaceOnTerrain(const World& world, const std::vector<WheelInfo>& wheels,
                                 const core::Pose2& pose, double clearance) {
  const Eigen::Matrix3d R_yaw = core::RotationFromRpy(0, 0, pose.yaw);
  const auto n = static_cast<Eigen::Index>(wheels.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd h(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const WheelInfo& w = wheels[static_cast<std::size_t>(i)];
    const Eigen::Vector3d p = Eigen::Vector3d(pose.x, pose.y, 0) + R_yaw * w.p_RC;
    const std::optional<double> ground = world.TerrainHeight(p.x(), p.y());
    if (!ground) {
      const Bounds3 b = world.TerrainBounds();
      std::ostringstream msg;
      msg << world.spec().file << ": robot.spawn (" << pose.x << ", " << pose.y << "): wheel '"
          << w.joint << "' is off the terrain, which spans x [" << b.min.x() << ", " << b.max.x()
          << "], y [" << b.min.y() << ", " << b.max.y() << "]; choose a spawn inside it";
      throw SpawnError(msg.str());
    }
    A.row(i) << 1.0, w.p_RC.x(), w.p_RC.y();
    h(i) = *ground;
  }
  // Plane z = a + b x + c y through the ground under the wheels, in the yawed robot frame.
  const Eigen::Vector3d plane = A.colPivHouseholderQr().solve(h);
  const double pitch = n >= 3 ? -std::atan(plane(1)) : 0.0;
  const double roll = n >= 3 ? std::atan(plane(2)) : 0.0;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.linear() = core::RotationFromRpy(roll, pitch, pose.yaw);
  double z = -1e300;
  for (Eigen::Index i = 0; i < n; ++i) {
    const WheelInfo& w = wheels[static_cast<std::size_t>(i)];
    z = std::max(z, h(i) + w.radius + clearance - (X_WR.linear() * w.p_RC).z());
  }
  X_WR.translation() = Eigen::Vector3d(pose.x, pose.y, z);
  return X_WR;
}

}  // namespace autoscan::sim::detail
