#include "autoscan/sim/husky_meshes.h"

#include <numbers>

namespace autoscan::sim {
namespace {

TriangleMesh Placed(TriangleMesh mesh, const Eigen::Vector3d& p,
                    const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  sim::TransformMesh(mesh, X);
  return mesh;
}

}  // namespace

std::vector<std::pair<std::string, TriangleMesh>> HuskyVisualMeshes() {
  // Chassis in base_link: body box from z = 0 (0.132 m ground clearance) up, a top plate,
  // front and rear bumpers (Clearpath's offsets x = +-0.48 m, z = 0.091 m) and a user rail.
  TriangleMesh chassis = Placed(MakeBox({0.9874, 0.5709, 0.2475}), {0, 0, 0.12375});
  sim::AppendMesh(chassis, Placed(MakeBox({0.80, 0.54, 0.006}), {0, 0, 0.2505}));
  for (double x : {0.48, -0.48}) {
    sim::AppendMesh(chassis, Placed(MakeBox({0.04, 0.62, 0.07}), {x, 0, 0.091}));
  }
  for (double y : {0.2, -0.2}) {
    sim::AppendMesh(chassis, Placed(MakeBox({0.55, 0.02, 0.02}), {0.0, y, 0.2635}));
  }
  const Eigen::Matrix3d along_y =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  TriangleMesh wheel = Placed(MakeCylinder(0.1651, 0.1143, 32), Eigen::Vector3d::Zero(), along_y);
  sim::AppendMesh(wheel, Placed(MakeCylinder(0.08, 0.1163, 16), Eigen::Vector3d::Zero(), along_y));
  TriangleMesh mast = Placed(MakeBox({0.05, 0.05, 0.35}), {0, 0, 0.175});
  TriangleMesh lidar = MakeCylinder(0.058, 0.0764, 32);
  return {{"chassis", chassis}, {"wheel", wheel}, {"mast", mast}, {"lidar", lidar}};
}

}  // namespace autoscan::sim
