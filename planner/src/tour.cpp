#include "autoscan/planner/tour.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void Validate(const TourProblem& p) {
  const Eigen::Index n = p.cost.rows();
  if (n == 0 || p.cost.cols() != n) {
    throw PlannerInputError("tour cost matrix is " + std::to_string(p.cost.rows()) + " x " +
                            std::to_string(p.cost.cols()) + "; it must be square and non-empty");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double c = p.cost(i, j);
      if (!std::isfinite(c) || c < 0) {
        throw PlannerInputError("tour cost(" + std::to_string(i) + ", " + std::to_string(j) +
                                ") = " + std::to_string(c) + "; costs must be finite and >= 0");
      }
    }
  }
  if (p.start < 0 || p.start >= n) {
    throw PlannerInputError("tour start " + std::to_string(p.start) + " is not a node (0.." +
                            std::to_string(n - 1) + ")");
  }
  if (p.end && (*p.end < 0 || *p.end >= n)) {
    throw PlannerInputError("tour end " + std::to_string(*p.end) + " is not a node (0.." +
                            std::to_string(n - 1) + ")");
  }
}

// Held-Karp over the nodes other than start: best[mask][k] is the cheapest path from start
// through exactly the nodes in mask, ending at the k-th of them.
Tour HeldKarp(const TourProblem& p) {
  const int n = static_cast<int>(p.cost.rows());
  const bool closed = p.end && *p.end == p.start;
  const bool fixed_end = p.end && !closed;
  std::vector<int> others;
  for (int i = 0; i < n; ++i) {
    if (i != p.start) others.push_back(i);
  }
  const int m = static_cast<int>(others.size());
  Tour tour;
  tour.optimal = true;
  if (m == 0) {
    tour.order = {p.start};
    tour.cost = closed ? p.cost(p.start, p.start) : 0.0;
    return tour;
  }
  const std::size_t subsets = std::size_t{1} << m;
  std::vector<double> best(subsets * static_cast<std::size_t>(m), kInf);
  std::vector<std::int8_t> parent(subsets * static_cast<std::size_t>(m), -1);
  auto at = [m](std::size_t mask, int k) { return mask * static_cast<std::size_t>(m) + k; };
  for (int k = 0; k < m; ++k) best[at(std::size_t{1} << k, k)] = p.cost(p.start, others[k]);
  for (std::size_t mask = 1; mask < subsets; ++mask) {
    for (int k = 0; k < m; ++k) {
      const double here = best[at(mask, k)];
      if (!(mask & (std::size_t{1} << k)) || here == kInf) continue;
      for (int next = 0; next < m; ++next) {
        if (mask & (std::size_t{1} << next)) continue;
        const std::size_t grown = mask | (std::size_t{1} << next);
        const double c = here + p.cost(others[k], others[next]);
        if (c < best[at(grown, next)]) {
          best[at(grown, next)] = c;
          parent[at(grown, next)] = static_cast<std::int8_t>(k);
        }
      }
    }
  }
  const std::size_t full = subsets - 1;
  int last = -1;
  double total = kInf;
  for (int k = 0; k < m; ++k) {
    if (fixed_end && others[k] != *p.end) continue;
    const double c = best[at(full, k)] + (closed ? p.cost(others[k], p.start) : 0.0);
    if (c < total) {
      total = c;
      last = k;
    }
  }
  std::vector<int> reversed;
  std::size_t mask = full;
  for (int k = last; k >= 0;) {
    reversed.push_back(others[k]);
    const int before = parent[at(mask, k)];
    mask &= ~(std::size_t{1} << k);
    k = before;
  }
  tour.order = {p.start};
  tour.order.insert(tour.order.end(), reversed.rbegin(), reversed.rend());
  tour.cost = total;
  return tour;
}

// Local search on a sequence whose first element (and, when `last_fixed`, last) stays put.
// For closed tours the sequence ends with start again.
class Improver {
 public:
  Improver(const Eigen::MatrixXd& cost, std::vector<int> seq, bool last_fixed)
      : c_(cost), seq_(std::move(seq)), last_fixed_(last_fixed) {}

  // One pass of 2-opt then Or-opt; true when something improved.
  bool Pass() { return TwoOpt() | OrOpt(); }
  const std::vector<int>& seq() const { return seq_; }

 private:
  double Cost(const std::vector<int>& s) const {
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) total += c_(s[i], s[i + 1]);
    return total;
  }
  int Hi() const { return static_cast<int>(seq_.size()) - (last_fixed_ ? 2 : 1); }

  // Reverses seq[i..j]; prefix sums of the forward and backward legs make each try O(1).
  bool TwoOpt() {
    const int size = static_cast<int>(seq_.size());
    std::vector<double> fwd(size, 0.0), bwd(size, 0.0);
    for (int k = 1; k < size; ++k) {
      fwd[k] = fwd[k - 1] + c_(seq_[k - 1], seq_[k]);
      bwd[k] = bwd[k - 1] + c_(seq_[k], seq_[k - 1]);
    }
    bool improved = false;
    for (int i = 1; i < Hi() && !improved; ++i) {
      for (int j = i + 1; j <= Hi(); ++j) {
        const int a = seq_[i - 1], first = seq_[i], last = seq_[j];
        const bool has_right = j + 1 < size;
        const double before =
            c_(a, first) + (fwd[j] - fwd[i]) + (has_right ? c_(last, seq_[j + 1]) : 0.0);
        const double after =
            c_(a, last) + (bwd[j] - bwd[i]) + (has_right ? c_(first, seq_[j + 1]) : 0.0);
        if (after < before - 1e-12) {
          std::reverse(seq_.begin() + i, seq_.begin() + j + 1);
          improved = true;
          break;
        }
      }
    }
    return improved;
  }

  // Moves a run of 1 to 3 nodes elsewhere: the first move (by run length, start, then place) that
  // makes the sequence's summed cost less than the current one's by more than 1e-12.
  bool OrOpt() {
    const double current = Cost(seq_);
    const int size = static_cast<int>(seq_.size());
    for (int len = 1; len <= 3; ++len) {
      for (int i = 1; i + len - 1 <= Hi(); ++i) {
        const int hi = size - len - (last_fixed_ ? 1 : 0);
        for (int at = 1; at <= hi; ++at) {
          if (at != i && Improves(i, len, at, current)) {
            seq_ = Moved(i, len, at);
            return true;
          }
        }
      }
    }
    return false;
  }

  // Whether moving seq[i, i + len) to before the at-th node of the rest improves the cost. The
  // change in cost from the six legs involved settles nearly every try; only where it lies within
  // the sums' rounding of the threshold is the moved sequence summed leg by leg as the test
  // requires (the same answer as summing every try, without the sums).
  bool Improves(int i, int len, int at, double current) const {
    const int size = static_cast<int>(seq_.size());
    const auto rest = [&](int m) { return seq_[m < i ? m : m + len]; };
    const int first = seq_[i], last = seq_[i + len - 1], before = seq_[i - 1];
    const bool has_after = i + len < size, has_next = at < size - len;
    double change = -c_(before, first), involved = c_(before, first);
    if (has_after) {
      const int after = seq_[i + len];
      change += c_(before, after) - c_(last, after);
      involved += c_(before, after) + c_(last, after);
    }
    const int x = rest(at - 1);
    change += c_(x, first);
    involved += c_(x, first);
    if (has_next) {
      const int y = rest(at);
      change += c_(last, y) - c_(x, y);
      involved += c_(last, y) + c_(x, y);
    }
    const double rounding =
        8.0 * (size + 8) * std::numeric_limits<double>::epsilon() * (current + involved);
    if (change >= -1e-12 + rounding) return false;
    const auto node = [&](int k) {
      if (k < at) return rest(k);
      if (k < at + len) return seq_[i + k - at];
      return rest(k - len);
    };
    double total = 0.0;
    for (int k = 0; k + 1 < size; ++k) total += c_(node(k), node(k + 1));
    return total < current - 1e-12;
  }

  std::vector<int> Moved(int i, int len, int at) const {
    std::vector<int> rest(seq_.begin(), seq_.begin() + i);
    rest.insert(rest.end(), seq_.begin() + i + len, seq_.end());
    std::vector<int> moved(rest.begin(), rest.begin() + at);
    moved.insert(moved.end(), seq_.begin() + i, seq_.begin() + i + len);
    moved.insert(moved.end(), rest.begin() + at, rest.end());
    return moved;
  }

  const Eigen::MatrixXd& c_;
  std::vector<int> seq_;
  bool last_fixed_;
};

Tour Heuristic(const TourProblem& p, const TourParams& params) {
  const int n = static_cast<int>(p.cost.rows());
  const bool closed = p.end && *p.end == p.start;
  const bool fixed_end = p.end && !closed;
  // Nearest neighbour, leaving a fixed end for last.
  std::vector<bool> used(n, false);
  std::vector<int> seq = {p.start};
  used[p.start] = true;
  if (fixed_end) used[*p.end] = true;
  while (static_cast<int>(seq.size()) < n - (fixed_end ? 1 : 0)) {
    int next = -1;
    for (int j = 0; j < n; ++j) {
      if (!used[j] && (next < 0 || p.cost(seq.back(), j) < p.cost(seq.back(), next))) next = j;
    }
    used[next] = true;
    seq.push_back(next);
  }
  if (fixed_end) seq.push_back(*p.end);
  if (closed) seq.push_back(p.start);
  Improver improver(p.cost, seq, closed || fixed_end);
  Tour tour;
  const auto start = std::chrono::steady_clock::now();
  for (int pass = 0; pass < params.max_passes && improver.Pass(); ++pass) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > params.time_limit_s) {
      tour.time_capped = true;
      break;
    }
  }
  tour.order = improver.seq();
  if (closed) tour.order.pop_back();
  tour.cost = TourCost(p.cost, tour.order, closed);
  return tour;
}

}  // namespace

double TourCost(const Eigen::MatrixXd& cost, const std::vector<int>& order, bool closed) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < order.size(); ++i) total += cost(order[i], order[i + 1]);
  if (closed && !order.empty()) total += cost(order.back(), order.front());
  return total;
}

Tour SolveTour(const TourProblem& problem, const TourParams& params) {
  Validate(problem);
  params.Validate();
  if (problem.cost.rows() <= std::min(params.exact_max_nodes, 20)) return HeldKarp(problem);
  return Heuristic(problem, params);
}

}  // namespace autoscan::planner
