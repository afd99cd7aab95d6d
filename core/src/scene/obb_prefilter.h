#pragma once
// Internal to the scene module: a cheap conservative pre-test before FCL's exact collision test.
//
// Every scene primitive and every robot shape is enclosed in an oriented bounding box (OBB): a box
// is its own OBB, a cylinder's is the box of its diameter and length. Two OBBs whose separating-axis
// test (the 15 axes of Gottschalk, Lin & Manocha, "OBBTree", SIGGRAPH 1996) finds a gap larger than
// `margin` cannot be in contact, so FCL need not be asked about that pair; every other pair goes to
// FCL, whose answer stands. The margin (larger than FCL's own tolerances, e.g. 10 um) makes the
// pre-test never declare "apart" a pair that FCL would call touching: the result of a query is the
// same as FCL's alone.
//
// ObbScene holds the scene primitives' OBBs, binned on a 2D grid over the Map xy plane (bin size
// 0.25 m) so that a query visits only the primitives near it. Immutable after construction;
// queries are const and keep their per-thread state in an ObbQueryScratch.
//
// Frames: Map. Units: m.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace baseplan::scene::detail {

struct Obb {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();      ///< Map [m]
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();    ///< columns: the box axes in Map
  Eigen::Vector3d half = Eigen::Vector3d::Zero();        ///< half extents along the axes [m]

  /// The OBB of a shape posed at X_MapShape with half extents `half` about its frame's origin.
  static Obb at(const Eigen::Isometry3d& X_MapShape, const Eigen::Vector3d& half);
  /// Axis-aligned bounds.
  void bounds(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;
};

/// True when the separating-axis test finds a gap > margin between a and b along one of the 15
/// axes (then they are apart by more than margin); false when they may touch.
bool obbSeparated(const Obb& a, const Obb& b, double margin);

/// True when a and b overlap by more than `margin` along every one of the 15 axes: two boxes that
/// do are in contact (the separating-axis theorem), so FCL need not be asked. False whenever two
/// edges are exactly parallel (a degenerate axis; FCL decides). Valid for boxes only — an OBB that
/// encloses a cylinder may overlap where the cylinder does not.
bool obbSurelyOverlap(const Obb& a, const Obb& b, double margin);

struct ObbQueryScratch {
  std::vector<std::uint32_t> stamp;  // per primitive: the query that last visited it
  std::uint32_t query = 0;
  std::vector<int> maybe;            // primitives the last query could not separate
};

class ObbScene {
 public:
  /// Adds a primitive with an identifying tag (e.g. the object it belongs to); returns its index.
  int add(const Obb& box, std::intptr_t tag);
  /// Call once after the last add().
  void finish();

  int size() const { return static_cast<int>(boxes_.size()); }
  const Obb& box(int k) const { return boxes_[k]; }

  /// The primitives (indices, ascending, deduplicated) that `query` may touch (obbSeparated false
  /// with `margin`), skipping those tagged `exclude_tag`; written to scratch.maybe. Returns whether
  /// there is any.
  bool mayTouch(const Obb& query, std::intptr_t exclude_tag, double margin,
                ObbQueryScratch& scratch) const;

 private:
  std::vector<Obb> boxes_;
  std::vector<std::intptr_t> tags_;
  std::vector<Eigen::Vector3d> lo_, hi_;  // per primitive: axis-aligned bounds
  double bin_ = 0.25, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> bins_;
};

}  // namespace baseplan::scene::detail
