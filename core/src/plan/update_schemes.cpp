#include "baseplan/plan/update_schemes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>
#include <tuple>

#include "baseplan/common/error.h"

namespace baseplan::plan {

const char* toString(Scheme s) {
  switch (s) {
    case Scheme::kRegAll:
      return "Reg/ALL";
    case Scheme::kRegUpdateR:
      return "Reg/updateR";
    case Scheme::kRegUpdateT:
      return "Reg/updateT";
    case Scheme::kRandAll:
      return "Rand/ALL";
    case Scheme::kRandUpdateR:
      return "Rand/updateR";
  }
  return "?";
}

namespace {

void finish(SchemeResult& r) {
  double s = 0, p = 0, pp = 0;
  for (const auto& round : r.rounds) {
    s += round.robustness;
    p += round.success;
    pp += round.plan_success;
    if (round.plan.status == Plan::Status::kNoPlan) r.status = SchemeResult::Status::kNoPlan;
    if (round.plan.status == Plan::Status::kPartial && r.status == SchemeResult::Status::kOk)
      r.status = SchemeResult::Status::kPartial;
  }
  r.average_robustness = r.rounds.empty() ? 0.0 : s / r.rounds.size();
  r.average_success = r.rounds.empty() ? 0.0 : p / r.rounds.size();
  r.average_plan_success = r.rounds.empty() ? 0.0 : pp / r.rounds.size();
  if (r.status != SchemeResult::Status::kOk) {
    for (const auto& round : r.rounds)
      if (round.plan.status != Plan::Status::kOk) {
        r.message = "round " + std::to_string(round.round) + ": " + round.plan.message;
        break;
      }
  }
}

// Reg/ALL's targets: per tray the AND of every object's mask.
std::vector<TrayMask> allObjectTargets(const std::vector<TrayObjectMasks>& trays) {
  std::vector<TrayMask> targets;
  for (const TrayObjectMasks& t : trays) {
    TrayMask tt{t.tray_id, t.object_masks[0], t.yaw, {}};
    for (const auto& m : t.object_masks) tt.mask &= m;
    tt.objects.resize(t.object_masks.size());
    std::iota(tt.objects.begin(), tt.objects.end(), 0);
    targets.push_back(std::move(tt));
  }
  return targets;
}

// The options an update round plans with: kStaticCount keeps within `budget` stops, most robust.
PlanOptions roundOptions(const PlanOptions& options, UpdateStops update_stops, int budget) {
  PlanOptions po = options;
  if (update_stops == UpdateStops::kStaticCount && budget > 0) {
    po.selection.objective = StopObjective::kMostRobust;
    po.selection.cover.max_stops = budget;
  }
  return po;
}

SchemeRound makeRound(int round, Plan plan) {
  SchemeRound r;
  r.round = round;
  r.robustness = plan.meanInscribedRadius();
  r.success = plan.meanSuccess();
  r.plan_success = plan.stops.empty() ? 0.0 : plan.success;
  r.plan = std::move(plan);
  return r;
}

// The start both scheme families share. A static scheme (Reg/ALL, Rand/ALL) plans `all_targets`
// once, repeats that plan in every round (at least one) and is then complete: returns true. An
// update scheme gets its stop budget (UpdateStops::kStaticCount: the stop count of the static
// plan of `all_targets`; else `all_targets` is not used): returns false.
bool planStaticOrBudget(bool is_static, int rounds, const grid::BaseGrid& grid,
                        const std::vector<TrayMask>& all_targets, const Eigen::Vector2d& start,
                        const Eigen::Vector2d& goal, const DistanceModel& distance,
                        const PlanOptions& options, UpdateStops update_stops,
                        SchemeResult& result) {
  if (is_static) {
    result.static_plan = true;
    const Plan plan = planSequence(grid, all_targets, start, goal, distance, options);
    for (int r = 0; r < std::max(rounds, 1); ++r) result.rounds.push_back(makeRound(r, plan));
    finish(result);
    return true;
  }
  result.update_stops = update_stops;
  if (update_stops == UpdateStops::kStaticCount)
    result.stop_budget = static_cast<int>(
        planSequence(grid, all_targets, start, goal, distance, options).stops.size());
  return false;
}

}  // namespace

const char* toString(UpdateStops u) { return u == UpdateStops::kStaticCount ? "static" : "fewest"; }

UpdateStops parseUpdateStops(const std::string& text) {
  std::string t = text;
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "fewest") return UpdateStops::kFewest;
  if (t == "static") return UpdateStops::kStaticCount;
  throw InputError::field("parseUpdateStops", "update_stops", "fewest or static", text);
}

int fillLevelFor(const std::vector<double>& levels, double remaining) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(levels.size()); ++i) {
    if (best < 0) {
      best = i;
      continue;
    }
    const double di = std::abs(levels[i] - remaining), db = std::abs(levels[best] - remaining);
    if (di < db - 1e-12 || (std::abs(di - db) <= 1e-12 && levels[i] > levels[best])) best = i;
  }
  return best;
}

std::vector<std::vector<int>> pairingPickOrder(const std::vector<std::vector<Eigen::Vector2d>>& p) {
  std::vector<std::vector<int>> orders(p.size());
  if (p.empty()) return orders;
  const int n0 = static_cast<int>(p[0].size());
  orders[0].resize(n0);
  std::iota(orders[0].begin(), orders[0].end(), 0);
  for (size_t t = 1; t < p.size(); ++t) {
    const int n = static_cast<int>(p[t].size());
    std::vector<std::tuple<double, int, int>> pairs;  // (distance, ref index, object index)
    for (int a = 0; a < n0; ++a)
      for (int b = 0; b < n; ++b) pairs.emplace_back((p[0][a] - p[t][b]).norm(), a, b);
    std::sort(pairs.begin(), pairs.end());
    std::vector<int> match(n0, -1);
    std::vector<char> used(n, 0);
    for (const auto& [d, a, b] : pairs)
      if (match[a] < 0 && !used[b]) {
        match[a] = b;
        used[b] = 1;
      }
    for (int a = 0; a < n0; ++a)
      if (match[a] >= 0) orders[t].push_back(match[a]);
    for (int b = 0; b < n; ++b)
      if (!used[b]) orders[t].push_back(b);
  }
  return orders;
}

SchemeResult runRegularScheme(Scheme scheme, const grid::BaseGrid& grid,
                              const std::vector<TrayObjectMasks>& trays, const Eigen::Vector2d& start,
                              const Eigen::Vector2d& goal, const DistanceModel& distance,
                              const PlanOptions& options, UpdateStops update_stops) {
  if (scheme != Scheme::kRegAll && scheme != Scheme::kRegUpdateR && scheme != Scheme::kRegUpdateT)
    throw InputError::field("runRegularScheme", "scheme", "Reg/ALL, Reg/updateR or Reg/updateT",
                            toString(scheme));
  std::vector<std::vector<int>> order(trays.size());
  int rounds = 0;
  for (size_t t = 0; t < trays.size(); ++t) {
    const int n = static_cast<int>(trays[t].object_masks.size());
    const std::string field = "trays[" + std::to_string(t) + "]";
    if (n == 0)
      throw InputError::field("runRegularScheme", field + ".object_masks",
                              "at least one object mask", "none");
    for (int j = 0; j < n; ++j)
      if (trays[t].object_masks[j].size() != grid.size())
        throw InputError::field("runRegularScheme",
                                field + ".object_masks[" + std::to_string(j) + "]",
                                std::to_string(grid.size()) + " cells",
                                std::to_string(trays[t].object_masks[j].size()));
    order[t] = trays[t].pick_order;
    if (order[t].empty()) {
      order[t].resize(n);
      std::iota(order[t].begin(), order[t].end(), 0);
    }
    std::vector<char> seen(n, 0);
    for (int o : order[t]) {
      if (o < 0 || o >= n || seen[o])
        throw InputError::field("runRegularScheme", field + ".pick_order",
                                "distinct object indices in 0.." + std::to_string(n - 1),
                                std::to_string(o));
      seen[o] = 1;
    }
    rounds = std::max(rounds, static_cast<int>(order[t].size()));
  }
  SchemeResult result;
  result.scheme = scheme;
  const bool is_static = scheme == Scheme::kRegAll;
  if (planStaticOrBudget(is_static, rounds, grid,
                         is_static || update_stops == UpdateStops::kStaticCount
                             ? allObjectTargets(trays)
                             : std::vector<TrayMask>{},
                         start, goal, distance, options, update_stops, result))
    return result;
  const PlanOptions round_options = roundOptions(options, update_stops, result.stop_budget);
  for (int r = 0; r < rounds; ++r) {
    std::vector<TrayMask> targets;
    for (size_t t = 0; t < trays.size(); ++t) {
      if (r >= static_cast<int>(order[t].size())) continue;
      TrayMask tt{
          trays[t].tray_id, trays[t].object_masks[order[t][r]], trays[t].yaw, {order[t][r]}};
      if (scheme == Scheme::kRegUpdateR)
        for (size_t k = r + 1; k < order[t].size(); ++k)
          tt.mask &= trays[t].object_masks[order[t][k]];
      targets.push_back(std::move(tt));
    }
    result.rounds.push_back(
        makeRound(r, planSequence(grid, targets, start, goal, distance, round_options)));
  }
  finish(result);
  return result;
}

SchemeResult runRandomScheme(Scheme scheme, const grid::BaseGrid& grid,
                             const std::vector<TrayLevelMasks>& trays, const Eigen::Vector2d& start,
                             const Eigen::Vector2d& goal, const DistanceModel& distance,
                             const PlanOptions& options, UpdateStops update_stops) {
  if (scheme != Scheme::kRandAll && scheme != Scheme::kRandUpdateR)
    throw InputError::field("runRandomScheme", "scheme", "Rand/ALL or Rand/updateR",
                            toString(scheme));
  int rounds = 0;
  for (size_t t = 0; t < trays.size(); ++t) {
    const TrayLevelMasks& tr = trays[t];
    const std::string field = "trays[" + std::to_string(t) + "]";
    if (tr.objects < 1)
      throw InputError::field("runRandomScheme", field + ".objects", ">= 1",
                              std::to_string(tr.objects));
    const bool needs_all = scheme == Scheme::kRandAll || update_stops == UpdateStops::kStaticCount;
    if (needs_all && tr.all_mask.size() != grid.size())
      throw InputError::field("runRandomScheme", field + ".all_mask",
                              std::to_string(grid.size()) + " cells",
                              std::to_string(tr.all_mask.size()));
    if (scheme == Scheme::kRandUpdateR) {
      if (tr.fill_levels.empty() || tr.fill_levels.size() != tr.level_masks.size())
        throw InputError::field("runRandomScheme", field + ".fill_levels",
                                "one fraction per level mask (at least one)",
                                std::to_string(tr.fill_levels.size()) + " levels, " +
                                    std::to_string(tr.level_masks.size()) + " masks");
      for (size_t l = 0; l < tr.fill_levels.size(); ++l) {
        if (!(tr.fill_levels[l] > 0 && tr.fill_levels[l] <= 1))
          throw InputError::field("runRandomScheme",
                                  field + ".fill_levels[" + std::to_string(l) + "]",
                                  "a fraction in (0, 1]", std::to_string(tr.fill_levels[l]));
        if (tr.level_masks[l].size() != grid.size())
          throw InputError::field(
              "runRandomScheme", field + ".level_masks[" + std::to_string(l) + "]",
              std::to_string(grid.size()) + " cells", std::to_string(tr.level_masks[l].size()));
      }
    }
    rounds = std::max(rounds, tr.objects);
  }
  SchemeResult result;
  result.scheme = scheme;
  const bool is_static = scheme == Scheme::kRandAll;
  std::vector<TrayMask> all_targets;
  if (is_static || update_stops == UpdateStops::kStaticCount)
    for (const auto& tr : trays) all_targets.push_back({tr.tray_id, tr.all_mask, tr.yaw, {}});
  if (planStaticOrBudget(is_static, rounds, grid, all_targets, start, goal, distance, options,
                         update_stops, result))
    return result;
  const PlanOptions round_options = roundOptions(options, update_stops, result.stop_budget);
  for (int r = 0; r < rounds; ++r) {
    std::vector<TrayMask> targets;
    for (const auto& tr : trays) {
      if (r >= tr.objects) continue;
      const double remaining = static_cast<double>(tr.objects - r) / tr.objects;
      targets.push_back(
          {tr.tray_id, tr.level_masks[fillLevelFor(tr.fill_levels, remaining)], tr.yaw, {}});
    }
    result.rounds.push_back(
        makeRound(r, planSequence(grid, targets, start, goal, distance, round_options)));
  }
  finish(result);
  return result;
}

Scheme parseRegularScheme(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "all") return Scheme::kRegAll;
  if (n == "updater") return Scheme::kRegUpdateR;
  if (n == "updatet") return Scheme::kRegUpdateT;
  throw InputError::field("parseRegularScheme", "scheme", "all, updateR or updateT", name);
}

const char* toString(SchemeResult::Status status) {
  switch (status) {
    case SchemeResult::Status::kOk:
      return "ok";
    case SchemeResult::Status::kPartial:
      return "partial";
    case SchemeResult::Status::kNoPlan:
      return "no_plan";
  }
  return "?";
}

}  // namespace baseplan::plan
