#include "autoscan/planner/guidance.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>

#include "autoscan/core/thread_pool.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/point_index.h"
#include "buckets.h"

namespace autoscan::planner {
namespace {

void CheckFinite(const Eigen::Vector3f& p, const char* what) {
  if (!p.allFinite()) throw PlannerInputError(std::string("guidance: ") + what + " is not finite");
}

}  // namespace

std::vector<float> DistanceTerm(const std::vector<Eigen::Vector3f>& ground,
                                const Eigen::Vector3f& robot, float sigma) {
  CheckFinite(robot, "the robot position");
  std::vector<float> phi_d(ground.size());
  const float s2 = sigma * sigma;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    if (!ground[i].allFinite()) {
      throw PlannerInputError("guidance: ground point " + std::to_string(i) +
                              " is not finite; drop NaN points first");
    }
    phi_d[i] = 1.0f - std::exp(-(ground[i] - robot).squaredNorm() / s2);  // Eq. (2)
  }
  return phi_d;
}

std::vector<float> MedialTerm(const std::vector<Eigen::Vector3f>& ground,
                              const std::vector<Eigen::Vector3f>& obstacles, float sigma) {
  const PointIndex obstacle_index(obstacles);
  std::vector<float> phi_m(ground.size(), 1.0f);
  if (obstacle_index.size() == 0 || ground.empty()) return phi_m;
  // The ground points taken square by square (1 m columns, row by row), each search starting
  // from the previous point's nearest obstacle: the same distances, found sooner.
  Eigen::Vector2f lo = ground.front().head<2>(), hi = lo;
  for (const Eigen::Vector3f& g : ground) {
    lo = lo.cwiseMin(g.head<2>());
    hi = hi.cwiseMax(g.head<2>());
  }
  long hint = -1;
  for (const std::uint32_t i : detail::GroupByColumn(ground, 1.0f, lo, hi).order) {
    float nearest = sigma;
    hint = obstacle_index.NearestFrom(hint, ground[i], &nearest);
    phi_m[i] = std::min(1.0f, nearest / sigma);  // Eq. (3)
  }
  return phi_m;
}

void ComputeExplorability(const std::vector<Eigen::Vector3f>& ground,
                          const std::vector<Eigen::Vector3f>& obstacles,
                          const Eigen::Vector3f& robot, const GuidanceParams& params,
                          GuidanceField& field) {
  params.Validate();
  field.phi_d = DistanceTerm(ground, robot, params.sigma);
  field.phi_m = MedialTerm(ground, obstacles, params.sigma);
  field.phi.resize(ground.size());
  for (std::size_t i = 0; i < ground.size(); ++i) {
    field.phi[i] = Explorability(field.phi_d[i], field.phi_m[i], params);  // (4)
  }
}

void ComputeObservability(const std::vector<Eigen::Vector3f>& ground,
                          const std::vector<Eigen::Vector3f>& obstacles,
                          const Eigen::Vector3f& viewpoint,
                          const std::vector<Eigen::Vector3f>& past_viewpoints,
                          const GuidanceParams& params, GuidanceField& field,
                          core::ThreadPool* pool) {
  params.Validate();
  CheckFinite(viewpoint, "the viewpoint");
  for (const Eigen::Vector3f& past : past_viewpoints) CheckFinite(past, "a past viewpoint");
  std::vector<Eigen::Vector3f> all = ground;
  all.insert(all.end(), obstacles.begin(), obstacles.end());
  // Hull 0 from the current viewpoint, then one per past viewpoint: independent of each other.
  std::vector<bool> on_ground(all.size(), false);
  std::fill(on_ground.begin(), on_ground.begin() + static_cast<long>(ground.size()), true);
  // The current viewpoint first, then the past ones.
  std::vector<Eigen::Vector3f> viewpoints = {viewpoint};
  viewpoints.insert(viewpoints.end(), past_viewpoints.begin(), past_viewpoints.end());
  const std::vector<Visibility> seen =
      VisibleFromEach(all, viewpoints, params.visibility, on_ground, pool);
  field.rho.assign(ground.size(), 0.0f);
  for (std::size_t i = 0; i < ground.size(); ++i) field.rho[i] = seen[0].visible[i] ? 1.0f : 0.0f;
  for (std::size_t k = 1; k < seen.size(); ++k) {
    for (std::size_t i = 0; i < ground.size(); ++i) {
      if (seen[k].visible[i]) field.rho[i] = 0.0f;  // seen before: not new
    }
  }
}

void ComputeTau(const std::vector<Eigen::Vector3f>& ground, const GuidanceParams& params,
                GuidanceField& field) {
  params.Validate();
  const std::size_t n = ground.size();
  if (field.rho.size() != n || field.phi.size() != n) {
    throw PlannerInputError("guidance: rho and phi must have one value per ground point");
  }
  // rho~: a Gaussian of rho over the ground plane, computed on a grid of sigma / 4 cells with a
  // separable kernel reaching 2 sigma (weights beyond are < 0.14): the sum of rho and the number
  // of points per cell are blurred, and each point reads their ratio at its cell.
  field.rho_smooth.assign(n, 0.0f);
  field.tau.resize(n);
  if (n > 0) {
    Eigen::Vector2f lo = ground[0].head<2>(), hi = lo;
    for (const Eigen::Vector3f& p : ground) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    // Coarser cells for a very wide cloud, so the grid stays within 4 M cells.
    float cell = 0.25f * params.smoothing_sigma;
    while ((hi.x() - lo.x()) / cell * ((hi.y() - lo.y()) / cell) > 4e6f) cell *= 2.0f;
    const int nx = static_cast<int>((hi.x() - lo.x()) / cell) + 1;
    const int ny = static_cast<int>((hi.y() - lo.y()) / cell) + 1;
    std::vector<std::size_t> cell_of(n);
    std::vector<double> sum(static_cast<std::size_t>(nx) * ny, 0.0), count(sum.size(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const int cx = std::min(nx - 1, static_cast<int>((ground[i].x() - lo.x()) / cell));
      const int cy = std::min(ny - 1, static_cast<int>((ground[i].y() - lo.y()) / cell));
      cell_of[i] = static_cast<std::size_t>(cy) * nx + cx;
      sum[cell_of[i]] += field.rho[i];
      count[cell_of[i]] += 1.0;
    }
    const int reach = static_cast<int>(std::ceil(2.0f * params.smoothing_sigma / cell));
    std::vector<double> kernel(2 * reach + 1);
    for (int k = -reach; k <= reach; ++k) {
      const double u = k * cell / params.smoothing_sigma;
      kernel[k + reach] = std::exp(-0.5 * u * u);
    }
    // One pass of the kernel along an axis: `lines` lines of `length` cells, `step` apart
    // within a line and `across` apart between lines.
    auto pass = [&](const std::vector<double>& in, std::vector<double>& out, int lines, int length,
                    std::size_t step, std::size_t across) {
      std::fill(out.begin(), out.end(), 0.0);
      for (int l = 0; l < lines; ++l) {
        for (int i = 0; i < length; ++i) {
          double& o = out[l * across + i * step];
          for (int k = std::max(-reach, -i); k <= std::min(reach, length - 1 - i); ++k) {
            o += kernel[k + reach] * in[l * across + (i + k) * step];
          }
        }
      }
    };
    auto blur = [&](std::vector<double>& grid) {
      std::vector<double> along_x(grid.size());
      pass(grid, along_x, ny, nx, 1, static_cast<std::size_t>(nx));
      pass(along_x, grid, nx, ny, static_cast<std::size_t>(nx), 1);
    };
    blur(sum);
    blur(count);
    for (std::size_t i = 0; i < n; ++i) {
      const double w = count[cell_of[i]];
      field.rho_smooth[i] =
          w > 0.0 ? static_cast<float>(std::clamp(sum[cell_of[i]] / w, 0.0, 1.0)) : 0.0f;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    field.tau[i] =
        params.lambda * field.phi[i] + (1.0f - params.lambda) * field.rho_smooth[i];  // (6)
  }
}

GuidanceField ComputeGuidance(const std::vector<Eigen::Vector3f>& ground,
                              const std::vector<Eigen::Vector3f>& obstacles,
                              const Eigen::Vector3f& robot, const Eigen::Vector3f& viewpoint,
                              const std::vector<Eigen::Vector3f>& past_viewpoints,
                              const GuidanceParams& params) {
  GuidanceField field;
  ComputeExplorability(ground, obstacles, robot, params, field);
  ComputeObservability(ground, obstacles, viewpoint, past_viewpoints, params, field);
  ComputeTau(ground, params, field);
  return field;
}

std::string SiteKindName(SiteKind kind) {
  switch (kind) {
    case SiteKind::kOpenArea:
      return "OA";
    case SiteKind::kBranchEntry:
      return "BE";
    case SiteKind::kFrontier:
      return "FR";
    case SiteKind::kWalk:
      return "RW";
    case SiteKind::kView:
      return "NV";
    case SiteKind::kExplore:
      return "EX";
    case SiteKind::kRoute:
      return "FS";
  }
  return "?";
}

SiteKind ClassifySite(const Site& s, const SiteParams& params) {
  return (s.phi_m > params.open_area_phi_m || s.rho_smooth >= 1.0f - 1e-6f)
             ? SiteKind::kOpenArea
             : SiteKind::kBranchEntry;
}

std::vector<Site> ExtractSites(const std::vector<Eigen::Vector3f>& ground,
                               const GuidanceField& field, const SiteParams& params) {
  if (field.tau.size() != ground.size() || field.phi_m.size() != ground.size() ||
      field.rho_smooth.size() != ground.size()) {
    throw PlannerInputError("sites: the field must have tau, phi_m and rho~ per ground point");
  }
  params.Validate();
  // By tau, highest first, ties in point order (a stable sort): tau's bits flipped so that
  // they order as -tau does (-0 taken as +0, which it equals).
  std::vector<std::uint32_t> descending(ground.size());
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const auto bits = std::bit_cast<std::uint32_t>(field.tau[i] + 0.0f);
    descending[i] = (bits & 0x80000000u) != 0 ? bits : ~(bits | 0x80000000u);
  }
  const std::vector<std::uint32_t> order = detail::OrderByKey(descending);
  // Eq. (7): a site is the maximum of tau within r_n of itself.
  std::vector<Site> sites;
  std::vector<Eigen::Vector3f> kept;
  for (const std::size_t i : order) {
    if (field.tau[i] < params.min_tau) break;  // sorted: the rest are lower
    const bool suppressed = std::any_of(kept.begin(), kept.end(), [&](const Eigen::Vector3f& k) {
      return (k - ground[i]).norm() < params.nms_radius;
    });
    if (suppressed) continue;
    kept.push_back(ground[i]);
    Site s;
    s.p = ground[i];
    s.point = i;
    s.tau = field.tau[i];
    s.phi_m = field.phi_m[i];
    s.rho_smooth = field.rho_smooth[i];
    s.kind = ClassifySite(s, params);
    sites.push_back(s);
  }
  if (!kept.empty()) {
    const PointIndex index(kept);
    for (Site& s : sites) {
      for (const std::size_t j : index.Knn(s.p, static_cast<std::size_t>(params.graph_k) + 1)) {
        if (kept[j] != s.p) s.neighbours.push_back(j);
      }
    }
  }
  return sites;
}

}  // namespace autoscan::planner
