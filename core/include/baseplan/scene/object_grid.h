#pragma once
// A grid of identical objects in a tray (the scenario shorthand `grid:` of scenario_loader.h):
// rows x columns boxes of one size, columns `pitch.x()` apart along the Tray x axis and rows
// `pitch.y()` apart along Tray y, all with the orientation of `X_TrayFirst`, the pose of the first
// object (row 0, column 0) in the Tray frame. Ids are id_prefix + number, numbered row by row
// (columns fastest) from first_number: a 3 x 4 grid gives o1..o4 in row 0, o5..o8 in row 1, ...
//
// Positions are rounded to 1 nm, so that a grid gives the very doubles one writes by hand:
// -0.12 + 0.08 is -0.039999999999999994 in floating point, rounded it is the double nearest to -0.04
// (the quotient of two integers is correctly rounded), which "-0.04" in a YAML file also parses to.
// Units m.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "baseplan/scene/scene.h"

namespace baseplan::scene {

struct ObjectGrid {
  int rows = 1;
  int columns = 1;
  Eigen::Vector2d pitch{0, 0};  ///< between columns (Tray x), between rows (Tray y) [m]
  Eigen::Isometry3d X_TrayFirst = Eigen::Isometry3d::Identity();  ///< row 0, column 0
  Eigen::Vector3d size{0, 0, 0};  ///< every object's full edge lengths [m]
  std::string id_prefix = "o";
  int first_number = 1;

  /// Empty when valid: rows, columns >= 1, rows * columns <= 10000, pitch >= 0, size > 0.
  std::string validate() const;
};

/// The grid's objects, row by row (columns fastest). Throws InputError when !validate().empty().
std::vector<TrayObject> expandObjectGrid(const ObjectGrid& grid);

}  // namespace baseplan::scene
