#pragma once
// The trial folder's plan, site and map files, gathered while the trial runs.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "autoscan/planner/guidance.h"
#include "autoscan/planner/scan_map.h"

namespace autoscan::app {

class TrialOutputs {
 public:
  /// One plan cycle's active sites and the visited ones, at trial time t.
  void AddSites(double t, const std::vector<planner::Site>& sites,
                const std::vector<Eigen::Vector3f>& visited);
  /// An adopted path, at trial time t.
  void AddPlan(double t, const std::vector<Eigen::Vector3f>& path);
  /// plan.csv (t,plan,x,y,z) and sites.csv (t,site,x,y,z,tau,kind), atomically.
  void WritePlans(const std::string& plan_file, const std::string& sites_file) const;
  /// map.pcd: the map's points (world frame) with label (the class of the nearest true surface:
  /// ground truth), confidence (1 - tau), ground (the planner's split), hits and scans.
  static void WriteMap(const std::string& file, const planner::ScanMap& map,
                       const std::vector<float>& confidence, const std::vector<int>& labels);

 private:
  std::string plan_csv_ = "t,plan,x,y,z\n";
  std::string sites_csv_ = "t,site,x,y,z,tau,kind\n";
  long plans_ = 0;
};

}  // namespace autoscan::app
