#pragma once
/// The guidance field of Sec. IV-A on the ground points of the planning area, and the visit
/// sites extracted from it (Sec. IV-A, Eq. 7).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/planner/visibility.h"

namespace autoscan::core {
class ThreadPool;
}  // namespace autoscan::core

namespace autoscan::planner {

/// The guidance field's params. Key, unit, range, meaning and source of each:
/// GuidanceParamTable().
struct GuidanceParams {
  float sigma = 12.0f;
  float omega = 0.5f;
  float lambda = 0.7f;
  float smoothing_sigma = 1.0f;
  VisibilityParams visibility;
  /// The paper's ablation (Sec. VI, Fig. ablation (b)): Eq. (4) without one of its terms, the
  /// other taking all the weight (omega 0 or 1). At least one stays on.
  bool distance_term = true;
  bool medial_term = true;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of GuidanceParams.
const core::ParamTable<GuidanceParams>& GuidanceParamTable();

/// The field at each ground point.
struct GuidanceField {
  std::vector<float> phi_d;       // Eq. (2): 1 - exp(-|p - p_r|^2 / sigma^2)
  std::vector<float> phi_m;       // Eq. (3): min(1, distance to the nearest obstacle / sigma)
  std::vector<float> phi;         // Eq. (4): omega phi_d + (1 - omega) phi_m
  std::vector<float> rho;         // newly observed: 1 or 0
  std::vector<float> rho_smooth;  // rho~: rho convolved with g
  std::vector<float> tau;         // Eq. (6): lambda phi + (1 - lambda) rho~ (phi as given)
};

/// Eq. (4): omega phi_d + (1 - omega) phi_m, or the one term left on by the ablation switches.
inline float Explorability(float phi_d, float phi_m, const GuidanceParams& params) {
  if (!params.distance_term) return phi_m;
  if (!params.medial_term) return phi_d;
  return params.omega * phi_d + (1.0f - params.omega) * phi_m;
}

/// Eq. (2) alone: 1 - exp(-|p - p_r|^2 / sigma^2) per ground point.
std::vector<float> DistanceTerm(const std::vector<Eigen::Vector3f>& ground,
                                const Eigen::Vector3f& robot, float sigma);
/// Eq. (3) alone: min(1, distance to the nearest obstacle point / sigma); 1 without obstacles.
std::vector<float> MedialTerm(const std::vector<Eigen::Vector3f>& ground,
                              const std::vector<Eigen::Vector3f>& obstacles, float sigma);

/// Eq. (2)-(4) for ground points around the robot position p_r (obstacles may be empty: then
/// phi_m = 1 everywhere).
void ComputeExplorability(const std::vector<Eigen::Vector3f>& ground,
                          const std::vector<Eigen::Vector3f>& obstacles,
                          const Eigen::Vector3f& robot, const GuidanceParams& params,
                          GuidanceField& field);

/// Observability rho. The paper writes rho = 1 - prod(1 - theta(p, p_r^t)) over the past k
/// viewpoints, "visible from any past viewpoint", but its text and Fig. 5 mean *newly observed*:
/// visible from the current viewpoint and hidden from every past one, so that high rho marks
/// points likely to reveal unknown space. This implements the text: rho = theta(p, now) x
/// prod(1 - theta(p, past)). Visibility is decided on ground and obstacles together (obstacles
/// occlude); with no past viewpoint every visible point is new. The viewpoints' hulls are built
/// on the pool's threads (the result does not depend on their number).
void ComputeObservability(const std::vector<Eigen::Vector3f>& ground,
                          const std::vector<Eigen::Vector3f>& obstacles,
                          const Eigen::Vector3f& viewpoint,
                          const std::vector<Eigen::Vector3f>& past_viewpoints,
                          const GuidanceParams& params, GuidanceField& field,
                          core::ThreadPool* pool = nullptr);

/// rho~ (Gaussian smoothing of rho over the ground points) and tau, Eq. (6), from field.phi
/// (which the caller may have replaced by its minimum over time).
void ComputeTau(const std::vector<Eigen::Vector3f>& ground, const GuidanceParams& params,
                GuidanceField& field);

/// All of the above. Throws PlannerInputError for weights outside [0, 1], non-positive scales or
/// non-finite positions.
GuidanceField ComputeGuidance(const std::vector<Eigen::Vector3f>& ground,
                              const std::vector<Eigen::Vector3f>& obstacles,
                              const Eigen::Vector3f& robot, const Eigen::Vector3f& viewpoint,
                              const std::vector<Eigen::Vector3f>& past_viewpoints,
                              const GuidanceParams& params = {});

/// A visit site.
/// kFrontier: a site ScanPlanner adds beside unscanned ground that no guidance site is near.
enum class SiteKind { kOpenArea, kBranchEntry, kFrontier, kWalk, kView, kExplore, kRoute };
/// "OA", "BE", "FR", "RW" (a random walk's goal), "NV" (a next-best-view candidate), "EX" (an
/// octree frontier cluster's goal) or "FS" (the end of a leg of a Fermat-spiral route).
std::string SiteKindName(SiteKind kind);

struct Site {
  Eigen::Vector3f p = Eigen::Vector3f::Zero();
  std::size_t point = 0;  // index of the ground point it sits on
  float tau = 0.0f, phi_m = 0.0f, rho_smooth = 0.0f;
  SiteKind kind = SiteKind::kBranchEntry;
  int frontier = 0;  // frontier cells within the reward radius (set by ScanPlanner)
  std::vector<std::size_t> neighbours;  // kNN site graph
};

/// The visit sites' params. Key, unit, range, meaning and source of each: SiteParamTable().
struct SiteParams {
  float nms_radius = 6.0f;
  int graph_k = 8;
  float min_tau = 0.3f;
  float open_area_phi_m = 0.8f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of SiteParams.
const core::ParamTable<SiteParams>& SiteParamTable();

/// Sec. IV-C: OA when phi_m > open_area_phi_m or rho~ = 1, BE otherwise.
SiteKind ClassifySite(const Site& s, const SiteParams& params);

/// Eq. (7) by greedy non-maximum suppression: ground points by descending tau (ties by index),
/// each kept when no kept site lies within nms_radius; then tau < min_tau dropped, OA/BE
/// classified and the kNN graph built. Deterministic.
std::vector<Site> ExtractSites(const std::vector<Eigen::Vector3f>& ground,
                               const GuidanceField& field, const SiteParams& params = {});

}  // namespace autoscan::planner
