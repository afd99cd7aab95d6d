#pragma once
// A plain scene of boxes and cylinders for the synthetic depth renderer, and builders for the
// scenes the tests and demos use: a tray, a table, a grid of boxes in a tray and a random pile of
// box- and cylinder-shaped parts in a bin.
//
// Units m, rad. Frames: `World` is any fixed frame the caller picks (often the tray frame itself).
// Tray frame (used by every builder below): origin at the centre of the top face of the tray's
// bottom plate (the inner floor surface), x along the tray length, y along its width, z up.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace baseplan::perception {

/// A solid box. The box frame is at its centre; its edges are along the frame's axes.
struct RenderBox {
  Eigen::Isometry3d X_WorldBox = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< full edge lengths along x, y, z [m]
  int id = 0;                                      ///< written to the id image where visible
};

/// A solid cylinder (capped). The cylinder frame is at its centre; its axis is the frame's z.
struct RenderCylinder {
  Eigen::Isometry3d X_WorldCylinder = Eigen::Isometry3d::Identity();
  double radius = 0;  ///< [m]
  double length = 0;  ///< full length along the local z [m]
  int id = 0;
};

/// The primitives of one scene. Ids need not be unique (all parts of a tray share one id);
/// the id image of a render tells which primitive is seen in each pixel.
struct RenderScene {
  std::vector<RenderBox> boxes;
  std::vector<RenderCylinder> cylinders;
};

/// Ids used by the builders by default. Parts get ids from kFirstPartId upwards.
constexpr int kNoHitId = -1;  ///< id image value where the ray hits nothing
constexpr int kTableId = 1;
constexpr int kTrayId = 2;
constexpr int kFirstPartId = 10;

/// An open tray: a bottom plate and four walls.
struct TrayGeometry {
  Eigen::Vector3d outer_size{0.4, 0.3,
                             0.1};  ///< outer length, width [m]; wall height above the floor [m]
  double wall_thickness = 0.01;     ///< [m]
  double bottom_thickness = 0.01;   ///< plate below the tray frame (z in [-t, 0]) [m]

  /// Inner floor extent along x and y [m] (outer size minus two walls).
  Eigen::Vector2d innerSize() const {
    return {outer_size.x() - 2 * wall_thickness, outer_size.y() - 2 * wall_thickness};
  }
  std::string validate() const;
};

/// Adds a tray (5 boxes, all with `id`) whose tray frame is X_WorldTray.
void addTray(RenderScene& scene, const Eigen::Isometry3d& X_WorldTray,
             const TrayGeometry& tray = {}, int id = kTrayId);

/// Adds a table: a slab of size_xy (x, y) and `thickness` whose top face centre is X_WorldTableTop
/// (z up out of the top face).
void addTable(RenderScene& scene, const Eigen::Isometry3d& X_WorldTableTop,
              const Eigen::Vector2d& size_xy = {1.2, 0.8}, double thickness = 0.04,
              int id = kTableId);

/// Adds rows x cols boxes of `box_size` standing on the tray floor in a grid centred in the tray,
/// with `gap` [m] between neighbouring boxes (real boxes seldom touch exactly: 2-3 mm is typical).
/// Boxes are along the tray axes, rotated by `yaw` [rad] about their own z. Ids first_id,
/// first_id+1, … row-major (row along y). Returns the ids. Throws InputError when the grid does not
/// fit in the tray.
std::vector<int> addBoxGrid(RenderScene& scene, const Eigen::Isometry3d& X_WorldTray,
                            const TrayGeometry& tray, int rows, int cols,
                            const Eigen::Vector3d& box_size, double gap = 0.003, double yaw = 0,
                            int first_id = kFirstPartId);

/// A random pile of parts in a bin (no physics): each part gets a random x, y, yaw inside the
/// tray's inner floor and is dropped onto the highest part already below its footprint (footprints
/// compared as axis-aligned rectangles in the tray frame, so parts never interpenetrate).
struct PileOptions {
  int part_count = 20;
  double cylinder_fraction = 0.4;              ///< probability that a part is a cylinder
  Eigen::Vector3d box_min{0.03, 0.02, 0.015};  ///< smallest box edge lengths [m]
  Eigen::Vector3d box_max{0.08, 0.05, 0.04};   ///< largest box edge lengths [m]
  double cylinder_radius_min = 0.008, cylinder_radius_max = 0.02;  ///< [m]
  double cylinder_length_min = 0.04, cylinder_length_max = 0.09;   ///< [m]
  double lying_cylinder_fraction = 0.7;  ///< cylinders lying on their side (axis horizontal)
  double max_height = 0.09;  ///< parts whose top would exceed this height are skipped [m]
  std::uint64_t seed = 1;
  int first_id = kFirstPartId;
  std::string validate() const;
};

/// Adds a random pile (see PileOptions) into the tray at X_WorldTray. Returns the number of parts
/// placed (parts that would stick out above max_height are dropped).
int addRandomPile(RenderScene& scene, const Eigen::Isometry3d& X_WorldTray,
                  const TrayGeometry& tray, const PileOptions& options = {});

}  // namespace baseplan::perception
