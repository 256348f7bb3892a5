#include "autoscan/trial/timeline.h"

#include <cstdio>

#include "autoscan/core/pose.h"

namespace autoscan::trial {
namespace {

void Append(std::string& out, const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  out += buffer;
}

}  // namespace

std::string TimelineCsv(const std::vector<TimelineRow>& rows,
                        const std::vector<sim::WheelInfo>& wheels,
                        const std::vector<std::string>& extra_columns) {
  std::string out = "t,x,y,z,roll,pitch,yaw,v,w,v_cmd,w_cmd";
  for (const auto& w : wheels) out += ",speed_" + w.joint;
  for (const auto& w : wheels) out += ",torque_" + w.joint;
  out += ",slip,energy,distance,odom_x,odom_y,odom_yaw,penetration";
  for (const std::string& c : extra_columns) out += "," + c;
  out += '\n';
  for (const TimelineRow& r : rows) {
    const sim::VehicleState& s = r.state;
    const Eigen::Vector3d p = s.X_WR.translation();
    const Eigen::Vector3d rpy = core::RpyFromRotation(s.X_WR.linear());
    Append(out, "%.6f", r.t);
    for (double v : {p.x(), p.y(), p.z(), rpy.x(), rpy.y(), rpy.z(), s.forward_speed, s.yaw_rate,
                     s.command.v, s.command.w}) {
      Append(out, ",%.6g", v);
    }
    for (double v : s.wheel_speed) Append(out, ",%.6g", v);
    for (double v : s.wheel_torque) Append(out, ",%.6g", v);
    for (double v : {s.slip, s.energy, s.distance, s.odometry.x, s.odometry.y, s.odometry.yaw,
                     s.max_penetration}) {
      Append(out, ",%.6g", v);
    }
    for (std::size_t i = 0; i < extra_columns.size(); ++i) {
      Append(out, ",%.6g", i < r.extra.size() ? r.extra[i] : 0.0);
    }
    out += '\n';
  }
  return out;
}

std::string TrajectoryTum(const std::vector<TimelineRow>& rows, bool believed) {
  std::string out = believed ? "# t x y z qx qy qz qw (root link in world as the robot believed "
                               "it, metres, TUM format)\n"
                             : "# t x y z qx qy qz qw (root link in world, metres, TUM format)\n";
  for (const TimelineRow& r : rows) {
    const Eigen::Isometry3d& X = believed && r.believed ? *r.believed : r.state.X_WR;
    const Eigen::Vector3d p = X.translation();
    const Eigen::Quaterniond q(X.linear());
    Append(out, "%.6f", r.t);
    for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) Append(out, " %.9g", v);
    out += '\n';
  }
  return out;
}

}  // namespace autoscan::trial
