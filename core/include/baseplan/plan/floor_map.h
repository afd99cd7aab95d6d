#pragma once
// 2D occupancy grid of the floor for routing the base between stops (paper V-E "shortest path",
// made to respect the scene: routes go around tables and obstacles, not through them).
//
// The free space is that of the base's centre: a cell is blocked when its centre lies within
// `inflation_radius` (the base radius, 0.30 m for Fetch) of any obstacle: an oriented rectangle or
// circle of the FloorFootprint (distance computed exactly from the shapes), or an extra occupied
// point (e.g. the OctoMap's occupied voxels between floor + ε and robot height projected to xy,
// fed from outside). All in the Map frame, metres.
//
// Shortest paths: when both endpoints are free and the straight segment is in line of sight
// (every cell it passes through, supercover, is free) that segment is the answer. Otherwise
// Dijkstra with 8-connectivity (a diagonal move needs both orthogonal neighbours free, so a path
// never squeezes between two diagonal blocked cells), followed by greedy string pulling: from each
// anchor the path advances along its cells while the segment from the anchor stays in line of
// sight, and takes the last such cell as the next vertex (an any-angle approximation, not Theta*).
// The returned length is that polyline's length: at most the 8-connected length, at least the true
// any-angle shortest length within the free cells. Every vertex and every segment of the polyline
// lies in free cells, except the first and last segments when an endpoint had to be snapped (see
// snap_radius).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace baseplan::plan {

struct FloorRect {
  Eigen::Vector2d centre{0, 0};        ///< Map [m]
  Eigen::Vector2d half_extents{0, 0};  ///< along the rectangle's own x, y [m], >= 0
  double yaw = 0.0;                    ///< rectangle x axis w.r.t. Map x [rad]
  /// This rectangle's inflation [m]; < 0: FloorMapOptions::inflation_radius (e.g. a table top
  /// with kick space blocks only the upper body, which reaches less far than the base).
  double inflation = -1.0;
};

struct FloorCircle {
  Eigen::Vector2d centre{0, 0};  ///< Map [m]
  double radius = 0.0;           ///< [m], >= 0
};

/// Obstacles on the floor in the Map frame: tables, tray stands, pillars.
struct FloorFootprint {
  std::vector<FloorRect> rects;
  std::vector<FloorCircle> circles;
};

/// Distance [m] from a Map point to a rectangle (0 on or inside it), the rectangle's rotation
/// computed once: the test FloorMap::addRect blocks a cell by (its centre within the rectangle's
/// inflation of it).
class RectDistance {
 public:
  explicit RectDistance(const FloorRect& rect);
  double operator()(const Eigen::Vector2d& p_Map) const;

 private:
  Eigen::Vector2d centre_, half_extents_;
  double cos_, sin_;
};

/// Distance [m] from a Map point to a circle (0 on or inside it), as FloorMap::addCircle tests it.
double circleDistance(const FloorCircle& circle, const Eigen::Vector2d& p_Map);

/// Most cells a FloorMap holds (one byte each): about a 350 m square at the default step.
inline constexpr double kMaxFloorMapCells = 5e7;

struct FloorMapOptions {
  double step = 0.05;              ///< cell size [m]
  double inflation_radius = 0.30;  ///< base radius [m] (Fetch: 0.30)
  double snap_radius =
      0.15;  ///< a blocked endpoint is moved to the nearest free cell within this [m]

  std::string validate() const;
};

struct FloorPath {
  enum class Status { kOk, kStartBlocked, kGoalBlocked, kUnreachable };
  Status status = Status::kOk;
  std::string message;
  double length = 0.0;                    ///< [m]; +inf when not kOk
  std::vector<Eigen::Vector2d> polyline;  ///< Map [m], from the query start to the query goal
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(FloorPath::Status status);

class FloorMap {
 public:
  /// Empty map (everything free) covering [min, max] in the Map frame. Throws InputError on bad
  /// bounds or options.
  FloorMap(const Eigen::Vector2d& min_Map, const Eigen::Vector2d& max_Map,
           const FloorMapOptions& options = {});
  /// Map covering the footprint's bounding box grown by `margin` [m] and by the extra points.
  /// Cells along x and y of a map covering [min, max] at `step` (as doubles: the count is checked
  /// against kMaxFloorMapCells before anything is cast or allocated; huge or NaN for bad bounds).
  static Eigen::Vector2d cellCounts(const Eigen::Vector2d& min_Map, const Eigen::Vector2d& max_Map,
                                    double step);
  static FloorMap fromFootprint(const FloorFootprint& footprint,
                                const std::vector<Eigen::Vector2d>& extra_points, double margin,
                                const FloorMapOptions& options = {});

  /// Blocks every cell whose centre is within inflation_radius (or rect.inflation) of the shape.
  void addRect(const FloorRect& rect);
  void addCircle(const FloorCircle& circle);
  void addFootprint(const FloorFootprint& footprint);
  /// Blocks every cell whose centre is within inflation_radius of any of the points (Map xy).
  void addOccupiedPoints(const std::vector<Eigen::Vector2d>& points_Map);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double step() const { return options_.step; }
  const Eigen::Vector2d& origin() const { return origin_; }  ///< centre of cell (0, 0)
  const FloorMapOptions& options() const { return options_; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_; }
  bool blocked(int ix, int iy) const { return !inside(ix, iy) || blocked_[iy * nx_ + ix] != 0; }
  /// Cell containing a Map point (may be outside the map).
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p_Map) const;
  Eigen::Vector2d cellCentre(int ix, int iy) const {
    return origin_ + options_.step * Eigen::Vector2d(ix, iy);
  }
  /// True when the point's cell is inside the map and free.
  bool isFree(const Eigen::Vector2d& p_Map) const;
  /// True when every cell the segment a-b passes through is free (supercover traversal).
  bool lineOfSight(const Eigen::Vector2d& a_Map, const Eigen::Vector2d& b_Map) const;
  int blockedCount() const;

  /// Shortest path a -> b (see the file comment).
  FloorPath shortestPath(const Eigen::Vector2d& a_Map, const Eigen::Vector2d& b_Map) const;
  /// Shortest paths from `source` to each target: one Dijkstra. result[i] goes to targets[i].
  std::vector<FloorPath> shortestPaths(const Eigen::Vector2d& source_Map,
                                       const std::vector<Eigen::Vector2d>& targets_Map) const;

 private:
  void blockWhere(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                  const std::function<double(const Eigen::Vector2d&)>& distance,
                  double inflation = -1.0);
  int snap(const Eigen::Vector2d& p) const;  // cell index or -1

  FloorMapOptions options_;
  Eigen::Vector2d origin_{0, 0};
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> blocked_;
};

}  // namespace baseplan::plan
