#include "baseplan/scene/collision_primitives.h"

#include <cmath>

namespace baseplan::scene {

void CollisionPrimitive::bounds(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
  const Eigen::Matrix3d R = X_MapPrimitive.linear();
  Eigen::Vector3d h;
  if (kind == Kind::kBox) {
    h = R.cwiseAbs() * (0.5 * size);
  } else {
    // A disc of radius r about axis a extends r * sqrt(1 - a_i^2) along Map axis i.
    const Eigen::Vector3d a = R.col(2);
    for (int i = 0; i < 3; ++i)
      h[i] = std::abs(a[i]) * 0.5 * size.z() + size.x() * std::sqrt(std::max(0.0, 1 - a[i] * a[i]));
  }
  lo = X_MapPrimitive.translation() - h;
  hi = X_MapPrimitive.translation() + h;
}

std::vector<CollisionPrimitive> collisionPrimitives(const Scenario& s) {
  std::vector<CollisionPrimitive> out;
  const auto box = [&](const BoxShape& b) {
    CollisionPrimitive p;
    p.id = b.id;
    p.X_MapPrimitive = b.X_MapBox;
    p.size = b.size;
    out.push_back(p);
  };
  for (int t = 0; t < static_cast<int>(s.trays.size()); ++t) {
    const Tray& tray = s.trays[t];
    for (BoxShape b : tray.partsInTrayFrame()) {
      b.X_MapBox = tray.X_MapTray * b.X_MapBox;
      box(b);
      out.back().moves_with_tray = true;
    }
    for (int o = 0; o < static_cast<int>(tray.objects.size()); ++o) {
      if (!tray.objects[o].solid) continue;
      CollisionPrimitive p;
      p.id = tray.id + "/" + tray.objects[o].id;
      p.X_MapPrimitive = tray.X_MapTray * tray.objects[o].X_TrayObject;
      p.size = tray.objects[o].size;
      p.tray = t;
      p.object = o;
      p.moves_with_tray = true;
      out.push_back(p);
    }
  }
  for (const Table& t : s.tables)
    for (const BoxShape& b : t.parts()) box(b);
  for (const Shelf& sh : s.shelves)
    for (const BoxShape& b : sh.parts()) box(b);
  for (const BoxShape& b : s.boxes) box(b);
  for (const CylinderShape& c : s.cylinders) {
    CollisionPrimitive p;
    p.kind = CollisionPrimitive::Kind::kCylinder;
    p.id = c.id;
    p.X_MapPrimitive = c.X_MapCylinder;
    p.size = Eigen::Vector3d(c.radius, c.radius, c.length);
    out.push_back(p);
  }
  return out;
}

}  // namespace baseplan::scene
