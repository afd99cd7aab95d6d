#include "baseplan/plan/floor_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "baseplan/common/error.h"
#include "infinity.h"

namespace baseplan::plan {

namespace {

std::string vec(const Eigen::Vector2d& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ")";
}
}  // namespace

std::string FloorMapOptions::validate() const {
  if (!(step > 0) || !std::isfinite(step)) return "step: expected a positive number of metres";
  if (!(inflation_radius >= 0) || !std::isfinite(inflation_radius))
    return "inflation_radius: expected a non-negative number of metres";
  if (!(snap_radius >= 0) || !std::isfinite(snap_radius))
    return "snap_radius: expected a non-negative number of metres";
  return {};
}

Eigen::Vector2d FloorMap::cellCounts(const Eigen::Vector2d& min_Map, const Eigen::Vector2d& max_Map,
                                     double step) {
  return {std::ceil((max_Map.x() - min_Map.x()) / step) + 1,
          std::ceil((max_Map.y() - min_Map.y()) / step) + 1};
}

FloorMap::FloorMap(const Eigen::Vector2d& min_Map, const Eigen::Vector2d& max_Map,
                   const FloorMapOptions& options)
    : options_(options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("FloorMap: options." + err);
  if (!min_Map.allFinite() || !max_Map.allFinite() || !(max_Map.x() > min_Map.x()) ||
      !(max_Map.y() > min_Map.y()))
    throw InputError::field("FloorMap", "bounds", "finite min < max",
                            vec(min_Map) + " .. " + vec(max_Map));
  const Eigen::Vector2d n = cellCounts(min_Map, max_Map, options.step);
  const double nx = n.x(), ny = n.y();
  if (!(nx * ny <= kMaxFloorMapCells))  // checked before the cast and the allocation
    throw InputError::field("FloorMap", "bounds/step",
                            "at most 5e7 cells (the scene's extent over the floor map's step)",
                            std::to_string(nx) + " x " + std::to_string(ny) + " cells: " +
                                vec(min_Map) + " .. " + vec(max_Map) + " at " +
                                std::to_string(options.step) + " m");
  nx_ = static_cast<int>(nx);
  ny_ = static_cast<int>(ny);
  origin_ = min_Map;
  blocked_.assign(static_cast<size_t>(nx_) * ny_, 0);
}

FloorMap FloorMap::fromFootprint(const FloorFootprint& footprint,
                                 const std::vector<Eigen::Vector2d>& extra_points, double margin,
                                 const FloorMapOptions& options) {
  if (!(margin >= 0) || !std::isfinite(margin))
    throw InputError::field("FloorMap::fromFootprint", "margin", "a non-negative number of metres",
                            std::to_string(margin));
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf), hi = Eigen::Vector2d::Constant(-kInf);
  auto grow = [&](const Eigen::Vector2d& p, double r) {
    lo = lo.cwiseMin(p - Eigen::Vector2d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector2d::Constant(r));
  };
  for (const auto& r : footprint.rects) grow(r.centre, r.half_extents.norm());
  for (const auto& c : footprint.circles) grow(c.centre, c.radius);
  for (const auto& p : extra_points) grow(p, 0.0);
  if (!lo.allFinite())
    throw InputError::field("FloorMap::fromFootprint", "footprint", "at least one shape or point",
                            "none");
  FloorMap map(lo - Eigen::Vector2d::Constant(margin), hi + Eigen::Vector2d::Constant(margin),
               options);
  map.addFootprint(footprint);
  map.addOccupiedPoints(extra_points);
  return map;
}

void FloorMap::blockWhere(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                          const std::function<double(const Eigen::Vector2d&)>& distance,
                          double inflation) {
  const double r = inflation >= 0 ? inflation : options_.inflation_radius;
  const Eigen::Vector2i c0 = cellOf(lo - Eigen::Vector2d::Constant(r)),
                        c1 = cellOf(hi + Eigen::Vector2d::Constant(r));
  for (int iy = std::max(0, c0.y()); iy <= std::min(ny_ - 1, c1.y()); ++iy)
    for (int ix = std::max(0, c0.x()); ix <= std::min(nx_ - 1, c1.x()); ++ix)
      if (distance(cellCentre(ix, iy)) <= r) blocked_[iy * nx_ + ix] = 1;
}

void FloorMap::addRect(const FloorRect& rect) {
  if (!rect.centre.allFinite() || !(rect.half_extents.array() >= 0).all() ||
      !std::isfinite(rect.yaw) || !std::isfinite(rect.inflation))
    throw InputError::field("FloorMap::addRect", "rect", "finite centre, yaw and half extents >= 0",
                            vec(rect.centre) + ", " + vec(rect.half_extents));
  const double c = std::cos(rect.yaw), s = std::sin(rect.yaw);
  const double ex = std::abs(c) * rect.half_extents.x() + std::abs(s) * rect.half_extents.y();
  const double ey = std::abs(s) * rect.half_extents.x() + std::abs(c) * rect.half_extents.y();
  blockWhere(rect.centre - Eigen::Vector2d(ex, ey), rect.centre + Eigen::Vector2d(ex, ey),
             RectDistance(rect), rect.inflation);
}

RectDistance::RectDistance(const FloorRect& rect)
    : centre_(rect.centre),
      half_extents_(rect.half_extents),
      cos_(std::cos(rect.yaw)),
      sin_(std::sin(rect.yaw)) {}

double RectDistance::operator()(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - centre_;
  const Eigen::Vector2d local(cos_ * d.x() + sin_ * d.y(), -sin_ * d.x() + cos_ * d.y());
  return (local.cwiseAbs() - half_extents_).cwiseMax(0.0).norm();
}

double circleDistance(const FloorCircle& circle, const Eigen::Vector2d& p) {
  return std::max(0.0, (p - circle.centre).norm() - circle.radius);
}

void FloorMap::addCircle(const FloorCircle& circle) {
  if (!circle.centre.allFinite() || !(circle.radius >= 0))
    throw InputError::field("FloorMap::addCircle", "circle", "finite centre and radius >= 0",
                            vec(circle.centre) + ", r = " + std::to_string(circle.radius));
  const Eigen::Vector2d e = Eigen::Vector2d::Constant(circle.radius);
  blockWhere(circle.centre - e, circle.centre + e,
             [&](const Eigen::Vector2d& p) { return circleDistance(circle, p); });
}

void FloorMap::addFootprint(const FloorFootprint& footprint) {
  for (const auto& r : footprint.rects) addRect(r);
  for (const auto& c : footprint.circles) addCircle(c);
}

void FloorMap::addOccupiedPoints(const std::vector<Eigen::Vector2d>& points_Map) {
  for (size_t i = 0; i < points_Map.size(); ++i) {
    const Eigen::Vector2d& q = points_Map[i];
    if (!q.allFinite())
      throw InputError::field("FloorMap::addOccupiedPoints", "points[" + std::to_string(i) + "]",
                              "finite xy", vec(q));
    blockWhere(q, q, [&](const Eigen::Vector2d& p) { return (p - q).norm(); });
  }
}

Eigen::Vector2i FloorMap::cellOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d f = (p - origin_) / options_.step;
  return {static_cast<int>(std::floor(f.x() + 0.5)), static_cast<int>(std::floor(f.y() + 0.5))};
}

bool FloorMap::isFree(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i c = cellOf(p);
  return !blocked(c.x(), c.y());
}

int FloorMap::blockedCount() const {
  return static_cast<int>(std::count(blocked_.begin(), blocked_.end(), std::uint8_t{1}));
}

bool FloorMap::lineOfSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // Amanatides-Woo traversal in cell coordinates (cell ix spans [ix - 1/2, ix + 1/2)); when the
  // segment passes exactly through a cell corner both side cells are checked (conservative).
  const Eigen::Vector2d fa = (a - origin_) / options_.step, fb = (b - origin_) / options_.step;
  Eigen::Vector2i c = cellOf(a);
  const Eigen::Vector2i cend = cellOf(b);
  if (blocked(c.x(), c.y())) return false;
  const Eigen::Vector2d d = fb - fa;
  const int sx = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0), sy = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
  auto firstT = [](double f, double df, int cell, int s) {
    if (s == 0) return kInf;
    const double edge = cell + 0.5 * s;
    return (edge - f) / df;
  };
  double tx = firstT(fa.x(), d.x(), c.x(), sx), ty = firstT(fa.y(), d.y(), c.y(), sy);
  const double dtx = sx ? 1.0 / std::abs(d.x()) : kInf, dty = sy ? 1.0 / std::abs(d.y()) : kInf;
  const int max_steps = std::abs(cend.x() - c.x()) + std::abs(cend.y() - c.y()) + 2;
  for (int k = 0; k < max_steps && c != cend; ++k) {
    if (std::min(tx, ty) > 1.0) break;
    if (std::abs(tx - ty) < 1e-12) {
      if (blocked(c.x() + sx, c.y()) || blocked(c.x(), c.y() + sy)) return false;
      c += Eigen::Vector2i(sx, sy);
      tx += dtx;
      ty += dty;
    } else if (tx < ty) {
      c.x() += sx;
      tx += dtx;
    } else {
      c.y() += sy;
      ty += dty;
    }
    if (blocked(c.x(), c.y())) return false;
  }
  return true;
}

int FloorMap::snap(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i c = cellOf(p);
  if (!blocked(c.x(), c.y())) return c.y() * nx_ + c.x();
  const int r = static_cast<int>(std::ceil(options_.snap_radius / options_.step));
  int best = -1;
  double best_d = kInf;
  for (int iy = c.y() - r; iy <= c.y() + r; ++iy)
    for (int ix = c.x() - r; ix <= c.x() + r; ++ix) {
      if (blocked(ix, iy)) continue;
      const double dd = (cellCentre(ix, iy) - p).norm();
      if (dd <= options_.snap_radius && dd < best_d) {
        best_d = dd;
        best = iy * nx_ + ix;
      }
    }
  return best;
}

FloorPath FloorMap::shortestPath(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return shortestPaths(a, {b}).front();
}

std::vector<FloorPath> FloorMap::shortestPaths(const Eigen::Vector2d& source,
                                               const std::vector<Eigen::Vector2d>& targets) const {
  std::vector<FloorPath> out(targets.size());
  const int s = snap(source);
  const bool source_free = isFree(source);
  std::vector<int> goal_cells(targets.size(), -1);
  int pending = 0;
  for (size_t i = 0; i < targets.size(); ++i) {
    out[i].length = kInf;
    if (s < 0) {
      out[i].status = FloorPath::Status::kStartBlocked;
      out[i].message = "start " + vec(source) +
                       " is blocked or outside the floor map (no free cell within snap_radius)";
      continue;
    }
    goal_cells[i] = snap(targets[i]);
    if (goal_cells[i] < 0) {
      out[i].status = FloorPath::Status::kGoalBlocked;
      out[i].message = "goal " + vec(targets[i]) +
                       " is blocked or outside the floor map (no free cell within snap_radius)";
      continue;
    }
    // A free straight segment is the shortest path there is: no search needed.
    if (source_free && isFree(targets[i]) && lineOfSight(source, targets[i])) {
      out[i].length = (targets[i] - source).norm();
      out[i].polyline = {source, targets[i]};
      goal_cells[i] = -1;
      continue;
    }
    ++pending;
  }
  if (pending == 0) return out;

  // Dijkstra over cell centres, 8-connected, no corner cutting; stops once every target is settled.
  const size_t n = blocked_.size();
  std::vector<double> dist(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> done(n, 0), is_goal(n, 0);
  for (int g : goal_cells)
    if (g >= 0) is_goal[g] = 1;
  int goals_left = 0;
  for (size_t g = 0; g < n; ++g) goals_left += is_goal[g];
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[s] = 0;
  queue.push({0.0, s});
  const double st = options_.step, sd = st * std::sqrt(2.0);
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!queue.empty() && goals_left > 0) {
    const auto [du, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (is_goal[u]) --goals_left;
    const int ux = u % nx_, uy = u / nx_;
    for (int k = 0; k < 8; ++k) {
      const int vx = ux + dx[k], vy = uy + dy[k];
      if (blocked(vx, vy)) continue;
      if (k >= 4 && (blocked(ux + dx[k], uy) || blocked(ux, uy + dy[k]))) continue;
      const int v = vy * nx_ + vx;
      const double nd = du + (k < 4 ? st : sd);
      if (nd < dist[v]) {
        dist[v] = nd;
        parent[v] = u;
        queue.push({nd, v});
      }
    }
  }

  for (size_t i = 0; i < targets.size(); ++i) {
    if (goal_cells[i] < 0) continue;  // blocked, or answered by line of sight
    FloorPath& p = out[i];
    if (!std::isfinite(dist[goal_cells[i]])) {
      p.status = FloorPath::Status::kUnreachable;
      p.message = "no free path from " + vec(source) + " to " + vec(targets[i]);
      continue;
    }
    std::vector<Eigen::Vector2d> raw;
    for (int c = goal_cells[i]; c >= 0; c = parent[c]) raw.push_back(cellCentre(c % nx_, c / nx_));
    std::reverse(raw.begin(), raw.end());
    // pts = query start, path cell centres, query goal. A free endpoint lies in its first/last
    // path cell, so its segment to that cell centre is free; a snapped one is kept verbatim.
    std::vector<Eigen::Vector2d> pts;
    pts.push_back(source);
    for (const auto& q : raw) pts.push_back(q);
    pts.push_back(targets[i]);
    const bool first = isFree(source), last = isFree(targets[i]);
    // String pulling over the free part [lo, hi] of pts.
    const size_t lo = first ? 0 : 1, hi = last ? pts.size() - 1 : pts.size() - 2;
    std::vector<Eigen::Vector2d> poly;
    for (size_t k = 0; k < lo; ++k) poly.push_back(pts[k]);
    size_t anchor = lo;
    poly.push_back(pts[anchor]);
    while (anchor < hi) {
      size_t j = anchor + 1;
      while (j + 1 <= hi && lineOfSight(pts[anchor], pts[j + 1])) ++j;
      poly.push_back(pts[j]);
      anchor = j;
    }
    for (size_t k = hi + 1; k < pts.size(); ++k) poly.push_back(pts[k]);
    p.polyline = std::move(poly);
    p.length = 0;
    for (size_t k = 1; k < p.polyline.size(); ++k)
      p.length += (p.polyline[k] - p.polyline[k - 1]).norm();
  }
  return out;
}

const char* toString(FloorPath::Status status) {
  switch (status) {
    case FloorPath::Status::kOk:
      return "ok";
    case FloorPath::Status::kStartBlocked:
      return "start_blocked";
    case FloorPath::Status::kGoalBlocked:
      return "goal_blocked";
    case FloorPath::Status::kUnreachable:
      return "unreachable";
  }
  return "?";
}

}  // namespace baseplan::plan
