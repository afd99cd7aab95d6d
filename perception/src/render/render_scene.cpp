#include "baseplan/perception/render_scene.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "baseplan/common/error.h"

namespace baseplan::perception {

namespace {

std::string vec3(const Eigen::Vector3d& v) {
  return "[" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         "]";
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// Axis-aligned footprint and height range of a placed part in the tray frame.
struct Footprint {
  double x0, x1, y0, y1, z_top;
};

}  // namespace

std::string TrayGeometry::validate() const {
  if (!(outer_size.array() > 0).all())
    return "outer_size: expected three positive numbers, got " + vec3(outer_size);
  if (!(wall_thickness > 0) || 2 * wall_thickness >= std::min(outer_size.x(), outer_size.y()))
    return "wall_thickness: expected in (0, half the smaller outer side), got " +
           std::to_string(wall_thickness);
  if (!(bottom_thickness > 0))
    return "bottom_thickness: expected positive, got " + std::to_string(bottom_thickness);
  return {};
}

std::string PileOptions::validate() const {
  if (part_count < 0) return "part_count: expected >= 0, got " + std::to_string(part_count);
  if (!(cylinder_fraction >= 0 && cylinder_fraction <= 1))
    return "cylinder_fraction: expected in [0, 1], got " + std::to_string(cylinder_fraction);
  if (!(lying_cylinder_fraction >= 0 && lying_cylinder_fraction <= 1))
    return "lying_cylinder_fraction: expected in [0, 1], got " +
           std::to_string(lying_cylinder_fraction);
  if (!(box_min.array() > 0).all() || !(box_max.array() >= box_min.array()).all())
    return "box_min, box_max: expected 0 < box_min <= box_max, got " + vec3(box_min) + ", " +
           vec3(box_max);
  if (!(cylinder_radius_min > 0) || cylinder_radius_max < cylinder_radius_min)
    return "cylinder_radius_min/max: expected 0 < min <= max";
  if (!(cylinder_length_min > 0) || cylinder_length_max < cylinder_length_min)
    return "cylinder_length_min/max: expected 0 < min <= max";
  if (!(max_height > 0)) return "max_height: expected positive, got " + std::to_string(max_height);
  return {};
}

void addTray(RenderScene& scene, const Eigen::Isometry3d& X_WorldTray, const TrayGeometry& tray,
             int id) {
  if (auto e = tray.validate(); !e.empty()) throw InputError("addTray: tray." + e);
  const double lx = tray.outer_size.x(), ly = tray.outer_size.y(), h = tray.outer_size.z();
  const double t = tray.wall_thickness, b = tray.bottom_thickness;
  auto add = [&](const Eigen::Isometry3d& X_TrayPart, const Eigen::Vector3d& size) {
    scene.boxes.push_back({X_WorldTray * X_TrayPart, size, id});
  };
  add(translation(0, 0, -b / 2), {lx, ly, b});
  const double zc = (h - b) / 2, hz = h + b;
  add(translation(lx / 2 - t / 2, 0, zc), {t, ly, hz});
  add(translation(-lx / 2 + t / 2, 0, zc), {t, ly, hz});
  add(translation(0, ly / 2 - t / 2, zc), {lx - 2 * t, t, hz});
  add(translation(0, -ly / 2 + t / 2, zc), {lx - 2 * t, t, hz});
}

void addTable(RenderScene& scene, const Eigen::Isometry3d& X_WorldTableTop,
              const Eigen::Vector2d& size_xy, double thickness, int id) {
  if (!(size_xy.array() > 0).all() || !(thickness > 0))
    throw InputError::field("addTable", "size_xy, thickness", "positive numbers",
                            std::to_string(size_xy.x()) + ", " + std::to_string(size_xy.y()) +
                                ", " + std::to_string(thickness));
  scene.boxes.push_back({X_WorldTableTop * translation(0, 0, -thickness / 2),
                         {size_xy.x(), size_xy.y(), thickness},
                         id});
}

std::vector<int> addBoxGrid(RenderScene& scene, const Eigen::Isometry3d& X_WorldTray,
                            const TrayGeometry& tray, int rows, int cols,
                            const Eigen::Vector3d& box_size, double gap, double yaw, int first_id) {
  if (auto e = tray.validate(); !e.empty()) throw InputError("addBoxGrid: tray." + e);
  if (rows <= 0 || cols <= 0)
    throw InputError::field("addBoxGrid", "rows, cols", "positive counts",
                            std::to_string(rows) + ", " + std::to_string(cols));
  if (!(box_size.array() > 0).all())
    throw InputError::field("addBoxGrid", "box_size", "three positive numbers", vec3(box_size));
  if (!(gap >= 0)) throw InputError::field("addBoxGrid", "gap", ">= 0", std::to_string(gap));
  // Footprint of one (yawed) box along the tray axes.
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const double fx = c * box_size.x() + s * box_size.y(), fy = s * box_size.x() + c * box_size.y();
  const double need_x = cols * fx + (cols - 1) * gap, need_y = rows * fy + (rows - 1) * gap;
  const Eigen::Vector2d inner = tray.innerSize();
  if (need_x > inner.x() || need_y > inner.y())
    throw InputError::field("addBoxGrid", "rows x cols x box_size",
                            "a grid that fits the tray floor " + std::to_string(inner.x()) + " x " +
                                std::to_string(inner.y()) + " m",
                            std::to_string(need_x) + " x " + std::to_string(need_y) + " m");
  std::vector<int> ids;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) {
      const double x = -need_x / 2 + fx / 2 + k * (fx + gap);
      const double y = -need_y / 2 + fy / 2 + r * (fy + gap);
      Eigen::Isometry3d X_TrayBox = translation(x, y, box_size.z() / 2);
      X_TrayBox.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      const int id = first_id + r * cols + k;
      scene.boxes.push_back({X_WorldTray * X_TrayBox, box_size, id});
      ids.push_back(id);
    }
  return ids;
}

int addRandomPile(RenderScene& scene, const Eigen::Isometry3d& X_WorldTray,
                  const TrayGeometry& tray, const PileOptions& options) {
  if (auto e = tray.validate(); !e.empty()) throw InputError("addRandomPile: tray." + e);
  if (auto e = options.validate(); !e.empty()) throw InputError("addRandomPile: options." + e);
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  const Eigen::Vector2d inner = tray.innerSize();
  std::vector<Footprint> placed;
  int count = 0;
  for (int i = 0; i < options.part_count; ++i) {
    const bool cylinder = unit(rng) < options.cylinder_fraction;
    const double yaw = uniform(-M_PI, M_PI);
    const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
    double hx = 0, hy = 0, height = 0;  // footprint half extents and height
    Eigen::Vector3d box_size;
    double radius = 0, length = 0;
    bool lying = false;
    if (cylinder) {
      radius = uniform(options.cylinder_radius_min, options.cylinder_radius_max);
      length = uniform(options.cylinder_length_min, options.cylinder_length_max);
      lying = unit(rng) < options.lying_cylinder_fraction;
      if (lying) {
        hx = c * length / 2 + s * radius;
        hy = s * length / 2 + c * radius;
        height = 2 * radius;
      } else {
        hx = hy = radius;
        height = length;
      }
    } else {
      for (int k = 0; k < 3; ++k) box_size[k] = uniform(options.box_min[k], options.box_max[k]);
      hx = (c * box_size.x() + s * box_size.y()) / 2;
      hy = (s * box_size.x() + c * box_size.y()) / 2;
      height = box_size.z();
    }
    const double x = uniform(-inner.x() / 2 + hx, inner.x() / 2 - hx);
    const double y = uniform(-inner.y() / 2 + hy, inner.y() / 2 - hy);
    if (!(inner.x() / 2 > hx && inner.y() / 2 > hy)) continue;  // part larger than the floor
    double z0 = 0;
    for (const Footprint& f : placed)
      if (x + hx > f.x0 && x - hx < f.x1 && y + hy > f.y0 && y - hy < f.y1)
        z0 = std::max(z0, f.z_top);
    if (z0 + height > options.max_height) continue;
    placed.push_back({x - hx, x + hx, y - hy, y + hy, z0 + height});
    Eigen::Isometry3d X_TrayPart = translation(x, y, z0 + height / 2);
    X_TrayPart.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    const int id = options.first_id + i;
    if (cylinder) {
      // Lying: the cylinder axis (local z) along the part's x direction.
      if (lying) X_TrayPart.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
      scene.cylinders.push_back({X_WorldTray * X_TrayPart, radius, length, id});
    } else {
      scene.boxes.push_back({X_WorldTray * X_TrayPart, box_size, id});
    }
    ++count;
  }
  return count;
}

}  // namespace baseplan::perception
