#include "trial_outputs.h"

#include <cmath>
#include <cstdio>

#include "autoscan/core/atomic_file.h"
#include "cloud_files.h"

namespace autoscan::app {

void TrialOutputs::AddSites(double t, const std::vector<planner::Site>& sites,
                            const std::vector<Eigen::Vector3f>& visited) {
  char row[200];
  long i = 0;
  for (const planner::Site& s : sites) {
    std::snprintf(row, sizeof row, "%.3f,%ld,%.3f,%.3f,%.3f,%.4f,%s\n", t, i++, s.p.x(), s.p.y(),
                  s.p.z(), s.tau, planner::SiteKindName(s.kind).c_str());
    sites_csv_ += row;
  }
  for (const Eigen::Vector3f& v : visited) {
    std::snprintf(row, sizeof row, "%.3f,%ld,%.3f,%.3f,%.3f,0,visited\n", t, i++, v.x(), v.y(),
                  v.z());
    sites_csv_ += row;
  }
}

void TrialOutputs::AddPlan(double t, const std::vector<Eigen::Vector3f>& path) {
  char row[160];
  for (const Eigen::Vector3f& q : path) {
    std::snprintf(row, sizeof row, "%.3f,%ld,%.3f,%.3f,%.3f\n", t, plans_, q.x(), q.y(), q.z());
    plan_csv_ += row;
  }
  ++plans_;
}

void TrialOutputs::WritePlans(const std::string& plan_file, const std::string& sites_file) const {
  core::WriteFileAtomically(plan_file, plan_csv_);
  core::WriteFileAtomically(sites_file, sites_csv_);
}

void TrialOutputs::WriteMap(const std::string& file, const planner::ScanMap& map,
                            const std::vector<float>& confidence, const std::vector<int>& labels) {
  FieldCloud cloud;
  std::vector<float> label, ground, hits, scans;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const planner::MapPoint& m = map.points()[i];
    cloud.points.push_back(m.p);
    label.push_back(labels[i] < 0 ? NAN : static_cast<float>(labels[i]));
    ground.push_back(m.ground ? 1.0f : 0.0f);
    hits.push_back(static_cast<float>(m.hits));
    scans.push_back(static_cast<float>(m.scans));
  }
  cloud.Set("label", std::move(label));
  cloud.Set("confidence", confidence);
  cloud.Set("ground", std::move(ground));
  cloud.Set("hits", std::move(hits));
  cloud.Set("scans", std::move(scans));
  WriteFieldPcd(cloud, file);
}

}  // namespace autoscan::app
