#pragma once
// The top view a user looks at (plan.png): the furniture and obstacles filled, every tray outlined
// and labelled (targets solid, non-targets dashed), each target tray's base region in its own
// colour, the stops' intersections, the stops numbered in route order with their inscribed
// circles and headings, start and goal, the route with its direction, metre axes and a scale bar,
// the frame named, and a legend. Drawn with Cairo (vector drawing with anti-aliasing and text),
// encoded as PNG.
//
// The view is plain data (TopView) so that any stage can draw one; topViewOf (top_view_of.h) fills
// it from a scenario, its regions and a plan. Frames: Map (x to the right, y up in the image).
// Units m, rad.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "baseplan/grid/base_grid.h"

namespace baseplan::report {

/// A filled obstacle footprint: a rotated rectangle (radius < 0) or a circle (radius >= 0).
struct TopViewShape {
  std::string label;       ///< drawn at its centre when it fits ("" : none)
  std::string kind;        ///< "table", "shelf", "box", "cylinder" (fill colour and legend entry)
  Eigen::Vector2d centre{0, 0};
  Eigen::Vector2d half_extents{0, 0};  ///< rectangle, along its own axes [m]
  double yaw = 0.0;                    ///< rectangle x axis w.r.t. Map x [rad]
  double radius = -1.0;                ///< circle [m]
};

struct TopViewTray {
  std::string id;
  Eigen::Isometry3d X_MapTray = Eigen::Isometry3d::Identity();
  Eigen::Vector2d footprint{0.4, 0.3};  ///< outer length (Tray x), width (Tray y) [m]
  bool target = true;                   ///< false: drawn dashed grey, "not a target"
  std::string note;                     ///< e.g. "not served: …" (shown in the legend)
  grid::RegionMask region;              ///< its base region on TopView::grid (empty: none)
};

struct TopViewStop {
  Eigen::Vector2d position{0, 0};  ///< Map [m]
  double yaw = 0.0;                ///< base heading at the first tray served [rad]
  double radius = 0.0;             ///< inscribed radius of the intersection [m]
  std::vector<std::string> trays;  ///< tray ids served here
  grid::RegionMask intersection;   ///< the stop's intersection on TopView::grid (empty: none)
  double success_probability = -1.0;  ///< shown when >= 0
};

struct TopView {
  std::string title;
  std::string subtitle;         ///< e.g. "scheme all, σ = 0.10 m, 2 stops, route 5.27 m"
  std::string frame_id = "map";
  grid::BaseGrid grid;          ///< the regions' grid (nx = 0: no regions drawn)
  std::vector<TopViewShape> obstacles;
  std::vector<TopViewTray> trays;
  std::vector<TopViewStop> stops;  ///< in route order (numbered 1, 2, …)
  bool has_start = false, has_goal = false;
  Eigen::Vector2d start{0, 0}, goal{0, 0};
  std::vector<Eigen::Vector2d> route;  ///< the travelled polyline, Map [m]
};

struct TopViewOptions {
  double pixels_per_metre = 0;  ///< 0: chosen so that the map's longer side is ~1100 px
  int max_map_pixels = 1600;    ///< upper bound on the map area's longer side [px]
  std::string validate() const;
};

/// The PNG bytes of the view. Throws InputError on invalid options or a mask whose size differs
/// from the grid's.
std::string renderTopView(const TopView& view, const TopViewOptions& options = {});

/// Writes renderTopView atomically. Throws InputError when it cannot.
void writeTopView(const std::string& path, const TopView& view, const TopViewOptions& options = {});

}  // namespace baseplan::report
