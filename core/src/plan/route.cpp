#include "baseplan/plan/route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "baseplan/common/error.h"
#include "infinity.h"

namespace baseplan::plan {

namespace {
constexpr int kExactHardLimit = 20;

// Full path P = [start, stops..., goal] as matrix indices.
double pathLength(const Eigen::MatrixXd& d, const std::vector<int>& P) {
  double s = 0;
  for (size_t k = 1; k < P.size(); ++k) s += d(P[k - 1], P[k]);
  return s;
}

Route heldKarp(const Eigen::MatrixXd& d, int n) {
  Route r;
  r.exact = true;
  const int goal = n + 1;
  if (n == 0) {
    r.length = d(0, goal);
    return r;
  }
  const size_t full = (size_t{1} << n);
  // dp[S * n + j]: shortest path from start through exactly the stops in S, ending at stop j in S.
  std::vector<double> dp(full * n, kInf);
  std::vector<std::int8_t> parent(full * n, -1);
  for (int j = 0; j < n; ++j) dp[(size_t{1} << j) * n + j] = d(0, j + 1);
  for (size_t S = 1; S < full; ++S) {
    for (int j = 0; j < n; ++j) {
      if (!(S >> j & 1)) continue;
      const double base = dp[S * n + j];
      if (!(base < kInf)) continue;
      for (int k = 0; k < n; ++k) {
        if (S >> k & 1) continue;
        const size_t T = S | (size_t{1} << k);
        const double v = base + d(j + 1, k + 1);
        if (v < dp[T * n + k]) {
          dp[T * n + k] = v;
          parent[T * n + k] = static_cast<std::int8_t>(j);
        }
      }
    }
  }
  double best = kInf;
  int last = -1;
  for (int j = 0; j < n; ++j) {
    const double v = dp[(full - 1) * n + j] + d(j + 1, goal);
    if (v < best) {
      best = v;
      last = j;
    }
  }
  if (last < 0) {
    r.status = Route::Status::kUnreachable;
    r.message = "no visiting order has finite length (some stop is unreachable)";
    r.length = kInf;
    return r;
  }
  r.length = best;
  size_t S = full - 1;
  for (int j = last; j >= 0;) {
    r.order.push_back(j);
    const int p = parent[S * n + j];
    S &= ~(size_t{1} << j);
    j = p;
  }
  std::reverse(r.order.begin(), r.order.end());
  return r;
}

// First-improvement 2-opt + Or-opt on the full path P (ends fixed). Returns the final length.
double localSearch(const Eigen::MatrixXd& d, std::vector<int>& P) {
  double cur = pathLength(d, P);
  const int m = static_cast<int>(P.size());
  std::vector<int> Q(P.size());
  bool improved = true;
  while (improved) {
    improved = false;
    // 2-opt: reverse P[i..k].
    for (int i = 1; i < m - 2 && !improved; ++i)
      for (int k = i + 1; k < m - 1 && !improved; ++k) {
        Q = P;
        std::reverse(Q.begin() + i, Q.begin() + k + 1);
        const double v = pathLength(d, Q);
        if (v < cur - 1e-12) {
          P.swap(Q);
          cur = v;
          improved = true;
        }
      }
    // Or-opt: move the block P[i..i+L) to before position t (outside the block).
    for (int L = 1; L <= 3 && !improved; ++L)
      for (int i = 1; i + L <= m - 1 && !improved; ++i)
        for (int t = 1; t <= m - 1 && !improved; ++t) {
          if (t >= i && t <= i + L) continue;
          Q.clear();
          for (int k = 0; k < m; ++k) {
            if (k == t)
              for (int b = 0; b < L; ++b) Q.push_back(P[i + b]);
            if (k >= i && k < i + L) continue;
            Q.push_back(P[k]);
          }
          const double v = pathLength(d, Q);
          if (v < cur - 1e-12) {
            P.swap(Q);
            cur = v;
            improved = true;
          }
        }
  }
  return cur;
}

Route heuristic(const Eigen::MatrixXd& d, int n, const RouteOptions& options) {
  Route r;
  r.exact = false;
  // Nearest neighbour from the start.
  std::vector<int> P{0};
  std::vector<char> used(n + 2, 0);
  for (int step = 0; step < n; ++step) {
    int best = -1;
    double bd = kInf;
    for (int j = 1; j <= n; ++j)
      if (!used[j] && (best < 0 || d(P.back(), j) < bd)) {
        bd = d(P.back(), j);
        best = j;
      }
    used[best] = 1;
    P.push_back(best);
  }
  P.push_back(n + 1);
  double best_len = localSearch(d, P);
  std::vector<int> best = P;
  std::mt19937_64 rng(options.seed);
  for (int round = 0; round < options.restarts && n >= 4; ++round) {
    // Double bridge on the interior: split into A|B|C|D and reconnect as A|C|B|D.
    std::vector<int> cut(3);
    std::uniform_int_distribution<int> pick(2, n);  // cut positions inside 1..n
    for (int& c : cut) c = pick(rng);
    std::sort(cut.begin(), cut.end());
    if (cut[0] == cut[1] || cut[1] == cut[2]) continue;
    std::vector<int> Q(best.begin(), best.begin() + cut[0]);
    Q.insert(Q.end(), best.begin() + cut[1], best.begin() + cut[2]);
    Q.insert(Q.end(), best.begin() + cut[0], best.begin() + cut[1]);
    Q.insert(Q.end(), best.begin() + cut[2], best.end());
    const double v = localSearch(d, Q);
    if (v < best_len - 1e-12) {
      best_len = v;
      best = Q;
    }
  }
  r.length = best_len;
  for (size_t k = 1; k + 1 < best.size(); ++k) r.order.push_back(best[k] - 1);
  if (!std::isfinite(best_len)) {
    r.status = Route::Status::kUnreachable;
    r.message = "no visiting order with finite length found (some stop is unreachable)";
  }
  return r;
}

}  // namespace

std::string RouteOptions::validate() const {
  if (exact_max_stops < 0 || exact_max_stops > kExactHardLimit)
    return "exact_max_stops: expected 0.." + std::to_string(kExactHardLimit);
  if (restarts < 0) return "restarts: expected >= 0";
  return {};
}

double routeLength(const Eigen::MatrixXd& d, const std::vector<int>& order) {
  const int n = static_cast<int>(d.rows()) - 2;
  std::vector<int> P{0};
  for (int o : order) P.push_back(o + 1);
  P.push_back(n + 1);
  return pathLength(d, P);
}

Route orderStops(const Eigen::MatrixXd& d, const RouteOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("orderStops: options." + err);
  if (d.rows() != d.cols() || d.rows() < 2)
    throw InputError::field("orderStops", "d", "a square matrix of size n+2 >= 2",
                            std::to_string(d.rows()) + " x " + std::to_string(d.cols()));
  for (int i = 0; i < d.rows(); ++i)
    for (int j = 0; j < d.cols(); ++j)
      if (std::isnan(d(i, j)) || d(i, j) < 0)
        throw InputError::field("orderStops",
                                "d(" + std::to_string(i) + ", " + std::to_string(j) + ")",
                                "a non-negative distance or +inf", std::to_string(d(i, j)));
  const int n = static_cast<int>(d.rows()) - 2;
  bool exact = false;
  switch (options.method) {
    case RouteOptions::Method::kAuto:
      exact = n <= options.exact_max_stops;
      break;
    case RouteOptions::Method::kExact:
      if (n > kExactHardLimit)
        throw InputError::field("orderStops", "method", "kExact with at most 20 stops",
                                std::to_string(n) + " stops");
      exact = true;
      break;
    case RouteOptions::Method::kHeuristic:
      exact = false;
      break;
  }
  if (n <= 3) exact = true;  // trivial sizes: the DP is the cheapest exact answer
  return exact ? heldKarp(d, n) : heuristic(d, n, options);
}

const char* toString(Route::Status status) {
  switch (status) {
    case Route::Status::kOk:
      return "ok";
    case Route::Status::kUnreachable:
      return "unreachable";
  }
  return "?";
}

}  // namespace baseplan::plan
