#include "baseplan/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace baseplan::scene {
namespace {

BoxShape box(const std::string& id, const Eigen::Isometry3d& X_WFrame,
             const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  BoxShape b;
  b.id = id;
  b.X_MapBox = X_WFrame * Eigen::Translation3d(centre);
  b.size = size;
  return b;
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

}  // namespace

std::vector<BoxShape> Tray::partsInTrayFrame() const {
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const double L = size.x(), W = size.y(), H = size.z(), t = wall_thickness, f = floor_thickness;
  const double zc = 0.5 * H - f;  // wall centre height (walls span [-f, H - f])
  std::vector<BoxShape> parts;
  parts.push_back(box(id + "/floor", I, {0, 0, -0.5 * f}, {L, W, f}));
  parts.push_back(box(id + "/wall_-x", I, {-0.5 * L + 0.5 * t, 0, zc}, {t, W, H}));
  parts.push_back(box(id + "/wall_+x", I, {0.5 * L - 0.5 * t, 0, zc}, {t, W, H}));
  parts.push_back(box(id + "/wall_-y", I, {0, -0.5 * W + 0.5 * t, zc}, {L - 2 * t, t, H}));
  parts.push_back(box(id + "/wall_+y", I, {0, 0.5 * W - 0.5 * t, zc}, {L - 2 * t, t, H}));
  return parts;
}

double Tray::baseYaw() const {
  if (std::isfinite(approach_yaw)) return approach_yaw;
  const Eigen::Vector3d x = X_MapTray.linear().col(0);
  return std::atan2(x.y(), x.x()) + M_PI / 2;
}

std::vector<int> Tray::targetIndices() const {
  std::vector<int> out;
  if (target_objects.empty()) {
    for (int i = 0; i < static_cast<int>(objects.size()); ++i) out.push_back(i);
  } else {
    for (const std::string& t : target_objects) out.push_back(objectIndex(t));
  }
  return out;
}

int Tray::objectIndex(const std::string& object_id) const {
  for (int i = 0; i < static_cast<int>(objects.size()); ++i)
    if (objects[i].id == object_id) return i;
  return -1;
}

std::vector<BoxShape> Table::parts() const {
  std::vector<BoxShape> parts;
  const double height = X_MapTable.translation().z();
  if (leg <= 0) {
    parts.push_back(
        box(id + "/block", X_MapTable, {0, 0, -0.5 * height}, {size.x(), size.y(), height}));
    return parts;
  }
  parts.push_back(
      box(id + "/top", X_MapTable, {0, 0, -0.5 * thickness}, {size.x(), size.y(), thickness}));
  const double leg_h = height - thickness;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const Eigen::Vector3d c(sx * (0.5 * size.x() - 0.5 * leg), sy * (0.5 * size.y() - 0.5 * leg),
                              -thickness - 0.5 * leg_h);
      parts.push_back(box(id + "/leg", X_MapTable, c, {leg, leg, leg_h}));
    }
  return parts;
}

std::vector<BoxShape> Shelf::parts() const {
  std::vector<BoxShape> parts;
  const double D = size.x(), W = size.y(), H = size.z(), t = thickness;
  parts.push_back(box(id + "/side_-y", X_MapShelf, {0, -0.5 * W + 0.5 * t, 0.5 * H}, {D, t, H}));
  parts.push_back(box(id + "/side_+y", X_MapShelf, {0, 0.5 * W - 0.5 * t, 0.5 * H}, {D, t, H}));
  parts.push_back(
      box(id + "/back", X_MapShelf, {0.5 * D - 0.5 * t, 0, 0.5 * H}, {t, W - 2 * t, H}));
  parts.push_back(box(id + "/top", X_MapShelf, {0, 0, H - 0.5 * t}, {D, W - 2 * t, t}));
  for (double h : board_heights)
    parts.push_back(box(id + "/board", X_MapShelf, {0, 0, h - 0.5 * t}, {D - t, W - 2 * t, t}));
  return parts;
}

int Scenario::trayIndex(const std::string& id) const {
  for (int i = 0; i < static_cast<int>(trays.size()); ++i)
    if (trays[i].id == id) return i;
  return -1;
}

int Scenario::objectCount() const {
  int n = 0;
  for (const Tray& t : trays) n += static_cast<int>(t.objects.size());
  return n;
}

int Scenario::globalObjectIndex(int tray, int object) const {
  int n = 0;
  for (int i = 0; i < tray; ++i) n += static_cast<int>(trays[i].objects.size());
  return n + object;
}

std::vector<int> Scenario::targetTrayIndices() const {
  std::vector<int> out;
  if (target_trays.empty()) {
    for (int i = 0; i < static_cast<int>(trays.size()); ++i) out.push_back(i);
  } else {
    for (const std::string& t : target_trays) out.push_back(trayIndex(t));
  }
  return out;
}

std::string BaseFootprint::validate() const {
  const auto bad = [](const char* field, bool positive, double v) -> std::string {
    if (std::isfinite(v) && v <= 10 && (positive ? v > 0 : v >= 0)) return "";
    std::ostringstream s;
    s << field << ": expected a number in " << (positive ? "(0, 10]" : "[0, 10]") << " m, got " << v;
    return s.str();
  };
  for (const std::string& e : {bad("radius", true, radius), bad("base_top", false, base_top),
                               bad("upper_body_radius", false, upper_body_radius),
                               bad("height", true, height)})
    if (!e.empty()) return e;
  return "";
}

std::string Scenario::validate() const {
  if (const std::string e = robot.footprint.validate(); !e.empty()) return "robot.footprint." + e;
  std::set<std::string> tray_ids;
  for (size_t i = 0; i < trays.size(); ++i) {
    const Tray& t = trays[i];
    const std::string f = "trays[" + std::to_string(i) + "]";
    if (t.id.empty()) return f + ".id: expected a non-empty string, got \"\"";
    if (!tray_ids.insert(t.id).second)
      return f + ".id: expected a unique id, got duplicate \"" + t.id + "\"";
    if (!(t.size.minCoeff() > 0) || !t.size.allFinite())
      return f + ".size: expected three positive numbers, got " + vec(t.size);
    if (!(t.wall_thickness > 0) || 2 * t.wall_thickness >= std::min(t.size.x(), t.size.y()))
      return f + ".wall_thickness: expected a positive number below half the tray's width, got " +
             std::to_string(t.wall_thickness);
    if (!(t.floor_thickness > 0) || t.floor_thickness >= t.size.z())
      return f + ".floor_thickness: expected a positive number below the tray's height, got " +
             std::to_string(t.floor_thickness);
    std::set<std::string> object_ids;
    for (size_t j = 0; j < t.objects.size(); ++j) {
      const TrayObject& o = t.objects[j];
      const std::string g = f + ".objects[" + std::to_string(j) + "]";
      if (o.id.empty()) return g + ".id: expected a non-empty string, got \"\"";
      if (!object_ids.insert(o.id).second)
        return g + ".id: expected an id unique in the tray, got duplicate \"" + o.id + "\"";
      if (!(o.size.minCoeff() > 0) || !o.size.allFinite())
        return g + ".size: expected three positive numbers, got " + vec(o.size);
      const Eigen::Vector3d p = o.X_TrayObject.translation();
      const Eigen::Vector2d inner = t.innerHalfExtents();
      const double hx = inner.x(), hy = inner.y();
      if (std::abs(p.x()) > hx || std::abs(p.y()) > hy || p.z() < 0)
        return g +
               ".pose: expected the object centre inside the tray (|x| <= " + std::to_string(hx) +
               ", |y| <= " + std::to_string(hy) + ", z >= 0), got " + vec(p);
    }
    for (size_t j = 0; j < t.target_objects.size(); ++j)
      if (t.objectIndex(t.target_objects[j]) < 0)
        return f + ".targets[" + std::to_string(j) + "]: expected an object id of tray \"" + t.id +
               "\", got \"" + t.target_objects[j] + "\"";
  }
  std::set<std::string> targets;
  for (size_t i = 0; i < target_trays.size(); ++i) {
    if (trayIndex(target_trays[i]) < 0)
      return "target_trays[" + std::to_string(i) + "]: expected a tray id, got \"" +
             target_trays[i] + "\"";
    if (!targets.insert(target_trays[i]).second)
      return "target_trays[" + std::to_string(i) + "]: expected each tray listed once, got \"" +
             target_trays[i] + "\" again";
  }
  for (size_t i = 0; i < tables.size(); ++i) {
    const Table& t = tables[i];
    const std::string f = "tables[" + std::to_string(i) + "]";
    if (!(t.size.minCoeff() > 0) || !(t.size.maxCoeff() <= 1000))
      return f + ".size: expected two positive numbers of at most 1000 m, got " +
             std::to_string(t.size.x()) + ", " + std::to_string(t.size.y());
    if (!(t.X_MapTable.translation().z() > t.thickness) || !(t.thickness > 0))
      return f + ".height: expected a height above the top's thickness";
    if (t.leg < 0 || 2 * t.leg > t.size.minCoeff())
      return f + ".leg: expected 0 <= leg <= size / 2";
  }
  for (size_t i = 0; i < shelves.size(); ++i) {
    const Shelf& s = shelves[i];
    const std::string f = "shelves[" + std::to_string(i) + "]";
    if (!(s.size.minCoeff() > 0))
      return f + ".size: expected three positive numbers, got " + vec(s.size);
    if (!(s.thickness > 0) || 2 * s.thickness >= s.size.minCoeff())
      return f + ".thickness: expected a positive number below half the smallest size";
    for (double h : s.board_heights)
      if (!(h > s.thickness && h < s.size.z()))
        return f + ".boards: expected heights in (thickness, height), got " + std::to_string(h);
  }
  for (size_t i = 0; i < boxes.size(); ++i)
    if (!(boxes[i].size.minCoeff() > 0))
      return "boxes[" + std::to_string(i) + "].size: expected three positive numbers, got " +
             vec(boxes[i].size);
  for (size_t i = 0; i < cylinders.size(); ++i)
    if (!(cylinders[i].radius > 0) || !(cylinders[i].length > 0))
      return "cylinders[" + std::to_string(i) + "]: expected positive radius and length";
  if (!(sigma >= 0) || !std::isfinite(sigma))
    return "sigma: expected a non-negative number, got " + std::to_string(sigma);
  if (!(robot.torso_height >= 0))
    return "robot.torso_height: expected >= 0, got " + std::to_string(robot.torso_height);
  if (const std::string e = grasps.validate(); !e.empty()) return "grasps." + e;
  return {};
}

double trayPenetration(const Tray& a, const Tray& b) {
  // Each tray body as a centre and half extents in the map frame (separating axis theorem).
  struct Body {
    Eigen::Vector3d centre, half;
    Eigen::Matrix3d axes;
  };
  const auto body = [](const Tray& t) {
    return Body{t.bodyCentreInMap(), 0.5 * t.size, t.X_MapTray.linear()};
  };
  const Body A = body(a), B = body(b);
  const Eigen::Vector3d d = B.centre - A.centre;
  const auto radius = [](const Body& s, const Eigen::Vector3d& axis) {
    return (s.axes.transpose() * axis).cwiseAbs().dot(s.half);
  };
  double least = std::numeric_limits<double>::infinity();
  const auto test = [&](Eigen::Vector3d axis) {
    const double n = axis.norm();
    if (n < 1e-9) return;  // parallel edges: covered by the face axes
    axis /= n;
    least = std::min(least, radius(A, axis) + radius(B, axis) - std::abs(d.dot(axis)));
  };
  for (int i = 0; i < 3; ++i) test(A.axes.col(i)), test(B.axes.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) test(A.axes.col(i).cross(B.axes.col(j)));
  return least;
}

std::vector<grasp::GraspSet> modelBasedGrasps(const Scenario& scenario) {
  // The tighter of the scenario's grasp options and the robot's gripper range.
  grasp::CuboidGraspOptions options = scenario.grasps;
  options.max_opening = std::min(options.max_opening, scenario.robot.gripper.max_opening);
  options.min_opening = std::max(options.min_opening, scenario.robot.gripper.min_opening);
  const bool none_fits = options.min_opening > options.max_opening;  // disjoint ranges
  std::vector<grasp::GraspSet> out;
  for (const Tray& t : scenario.trays)
    for (const TrayObject& o : t.objects)
      out.push_back(none_fits ? grasp::GraspSet{o.id, {}}
                              : grasp::cuboidGrasps(o.id, o.size, options));
  return out;
}

}  // namespace baseplan::scene
