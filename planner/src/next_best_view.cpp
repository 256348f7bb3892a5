#include "autoscan/planner/next_best_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "autoscan/planner/obstacle_band.h"

namespace autoscan::planner {

ViewGrid::ViewGrid(const std::vector<MapPoint>& map, const Eigen::Vector2f& centre, float half,
                   float cell, const std::function<bool(const Eigen::Vector2f&)>& counts)
    : lo_(centre - Eigen::Vector2f::Constant(half)),
      cell_(cell),
      n_(static_cast<int>(std::ceil(2.0f * half / cell))) {
  const auto cells = static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_);
  std::vector<float> lowest(cells, std::numeric_limits<float>::infinity());
  for (const MapPoint& m : map) {
    const long k = Index(m.p.head<2>());
    if (k < 0) continue;
    float& low = lowest[static_cast<std::size_t>(k)];
    low = std::min(low, m.p.z());
  }
  state_.assign(cells, kOpen);
  for (const MapPoint& m : map) {
    const long k = Index(m.p.head<2>());
    if (k < 0 || !m.labelled || m.ground) continue;
    const float above = m.p.z() - lowest[static_cast<std::size_t>(k)];
    if (above >= kObstacleBandLow && above <= kObstacleBandHigh) {
      state_[static_cast<std::size_t>(k)] = kBlocking;
    }
  }
  worth_.assign(cells, false);
  stamp_.assign(cells, 0);
  for (std::size_t c = 0; c < cells; ++c) {
    if (lowest[c] != std::numeric_limits<float>::infinity()) continue;
    state_[c] = kUnknown;
    const Eigen::Vector2f mid =
        lo_ + cell_ * Eigen::Vector2f(static_cast<float>(c % static_cast<std::size_t>(n_)) + 0.5f,
                                      static_cast<float>(c / static_cast<std::size_t>(n_)) + 0.5f);
    worth_[c] = !counts || counts(mid);
  }
}

long ViewGrid::Index(const Eigen::Vector2f& p) const {
  const float fx = (p.x() - lo_.x()) / cell_, fy = (p.y() - lo_.y()) / cell_;
  if (!(fx >= 0.0f && fy >= 0.0f && fx < static_cast<float>(n_) && fy < static_cast<float>(n_))) {
    return -1;
  }
  return static_cast<long>(fy) * n_ + static_cast<long>(fx);
}

ViewGrid::State ViewGrid::At(const Eigen::Vector2f& p) const {
  const long k = Index(p);
  return k < 0 ? kUnknown : state_[static_cast<std::size_t>(k)];
}

// Each ray steps half a cell at a time, so that it visits every cell it crosses but the corners
// it clips by less than that.
int ViewGrid::SweepGain(const Eigen::Vector2f& from, float range, int rays) const {
  ++sweep_;
  int gain = 0;
  const float step = 0.5f * cell_;
  const int steps = static_cast<int>(range / step);
  for (int r = 0; r < rays; ++r) {
    const float angle =
        2.0f * std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rays);
    const Eigen::Vector2f dir(std::cos(angle), std::sin(angle));
    for (int s = 1; s <= steps; ++s) {
      const long k = Index(from + (static_cast<float>(s) * step) * dir);
      if (k < 0) break;
      const auto c = static_cast<std::size_t>(k);
      if (state_[c] == kBlocking) break;
      if (state_[c] == kUnknown && worth_[c] && stamp_[c] != sweep_) {
        stamp_[c] = sweep_;
        ++gain;
      }
    }
  }
  return gain;
}

}  // namespace autoscan::planner
