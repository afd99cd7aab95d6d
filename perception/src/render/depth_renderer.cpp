#include "baseplan/perception/depth_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "baseplan/common/error.h"

namespace baseplan::perception {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ray p(t) = o + t d in the primitive's frame; d is the camera ray (u-cx)/fx, (v-cy)/fy, 1 rotated
// into that frame, so t is the depth z along the optical axis.
double intersectBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                    const Eigen::Vector3d& half) {
  double t0 = -kInf, t1 = kInf;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < -half[k] || o[k] > half[k]) return kInf;
      continue;
    }
    double a = (-half[k] - o[k]) / d[k], b = (half[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return kInf;
  }
  return t0;  // entry point (may be behind the camera; caller checks min_range)
}

double intersectCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r,
                         double half_len) {
  double best = kInf;
  // Lateral surface x^2 + y^2 = r^2 with |z| <= half_len: nearest entry.
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-18) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double t = (-b - std::sqrt(disc)) / a;
      const double z = o.z() + t * d.z();
      if (std::abs(z) <= half_len) best = t;
    }
  }
  // Caps z = +-half_len with x^2 + y^2 <= r^2.
  if (std::abs(d.z()) > 1e-18) {
    for (double zc : {-half_len, half_len}) {
      const double t = (zc - o.z()) / d.z();
      const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
      if (x * x + y * y <= r * r && t < best) best = t;
    }
  }
  return best;
}

struct PixelRect {
  int u0, u1, v0, v1;  // inclusive-exclusive
  bool empty() const { return u0 >= u1 || v0 >= v1; }
};

// Pixel bounds of a convex solid given by the corners of its local bounding box (X_CameraPart,
// half).
PixelRect projectBounds(const CameraIntrinsics& K, const Eigen::Isometry3d& X_CP,
                        const Eigen::Vector3d& half, double min_range, double max_range) {
  double umin = kInf, umax = -kInf, vmin = kInf, vmax = -kInf, zmin = kInf, zmax = -kInf;
  bool behind = false;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                                 (i & 4 ? 1 : -1) * half.z());
    const Eigen::Vector3d p = X_CP * corner;
    zmin = std::min(zmin, p.z());
    zmax = std::max(zmax, p.z());
    if (p.z() <= 1e-6) {
      behind = true;
      continue;
    }
    const Eigen::Vector2d uv = K.project(p);
    umin = std::min(umin, uv.x());
    umax = std::max(umax, uv.x());
    vmin = std::min(vmin, uv.y());
    vmax = std::max(vmax, uv.y());
  }
  if (zmax < min_range || zmin > max_range) return {0, 0, 0, 0};
  if (behind) return {0, K.width, 0, K.height};  // straddles the camera plane: test every pixel
  // Clamp in double first: corners just in front of the camera project far outside the image.
  auto clampTo = [](double x, int hi) {
    return static_cast<int>(std::min<double>(std::max<double>(x, -1.0), hi + 1.0));
  };
  PixelRect r;
  r.u0 = std::max(0, clampTo(std::floor(umin), K.width));
  r.u1 = std::min(K.width, clampTo(std::ceil(umax), K.width) + 1);
  r.v0 = std::max(0, clampTo(std::floor(vmin), K.height));
  r.v1 = std::min(K.height, clampTo(std::ceil(vmax), K.height) + 1);
  return r;
}

}  // namespace

std::string DepthRenderOptions::validate() const {
  if (!(noise_sigma >= 0)) return "noise_sigma: expected >= 0, got " + std::to_string(noise_sigma);
  if (!(dropped_fraction >= 0 && dropped_fraction < 1))
    return "dropped_fraction: expected in [0, 1), got " + std::to_string(dropped_fraction);
  if (!(min_range >= 0) || !(max_range > min_range))
    return "min_range, max_range: expected 0 <= min < max, got " + std::to_string(min_range) +
           ", " + std::to_string(max_range);
  return {};
}

DepthRender renderDepth(const RenderScene& scene, const CameraIntrinsics& K,
                        const Eigen::Isometry3d& X_WorldCamera, const DepthRenderOptions& options) {
  if (auto e = K.validate(); !e.empty()) throw InputError("renderDepth: intrinsics." + e);
  if (auto e = options.validate(); !e.empty()) throw InputError("renderDepth: options." + e);
  const int W = K.width, H = K.height;
  // z-buffer of the nearest hit, in double; id of that hit.
  std::vector<double> zbuf(static_cast<size_t>(W) * H, kInf);
  std::vector<int> idbuf(static_cast<size_t>(W) * H, kNoHitId);
  const Eigen::Isometry3d X_CameraWorld = X_WorldCamera.inverse();

  auto raster = [&](const Eigen::Isometry3d& X_CP, const Eigen::Vector3d& half, int id,
                    auto&& intersect) {
    const PixelRect rect = projectBounds(K, X_CP, half, options.min_range, options.max_range);
    if (rect.empty()) return;
    const Eigen::Isometry3d X_PC = X_CP.inverse();
    const Eigen::Vector3d o = X_PC.translation();
    const Eigen::Matrix3d R_PC = X_PC.linear();
    for (int v = rect.v0; v < rect.v1; ++v) {
      const double dy = (v - K.cy) / K.fy;
      for (int u = rect.u0; u < rect.u1; ++u) {
        const Eigen::Vector3d d = R_PC * Eigen::Vector3d((u - K.cx) / K.fx, dy, 1.0);
        const double t = intersect(o, d);
        if (!(t >= options.min_range) || t > options.max_range) continue;
        const size_t i = static_cast<size_t>(v) * W + u;
        if (t < zbuf[i]) {
          zbuf[i] = t;
          idbuf[i] = id;
        }
      }
    }
  };
  for (const RenderBox& b : scene.boxes) {
    const Eigen::Vector3d half = b.size / 2;
    raster(X_CameraWorld * b.X_WorldBox, half, b.id,
           [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
             return intersectBox(o, d, half);
           });
  }
  for (const RenderCylinder& c : scene.cylinders) {
    const Eigen::Vector3d half(c.radius, c.radius, c.length / 2);
    raster(X_CameraWorld * c.X_WorldCylinder, half, c.id,
           [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
             return intersectCylinder(o, d, c.radius, c.length / 2);
           });
  }

  DepthRender out;
  out.scene = scene;
  out.X_WorldCamera = X_WorldCamera;
  out.depth.create(H, W, CV_32FC1);
  out.true_depth.create(H, W, CV_32FC1);
  out.ids.create(H, W, CV_32SC1);
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> noise(0.0, options.noise_sigma > 0 ? options.noise_sigma : 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < H; ++v) {
    float* dz = out.depth.ptr<float>(v);
    float* tz = out.true_depth.ptr<float>(v);
    int* id = out.ids.ptr<int>(v);
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      id[u] = idbuf[i];
      if (zbuf[i] == kInf) {
        dz[u] = tz[u] = nan;
        continue;
      }
      ++out.hit_pixels;
      tz[u] = static_cast<float>(zbuf[i]);
      if (options.dropped_fraction > 0 && unit(rng) < options.dropped_fraction) {
        dz[u] = nan;
        ++out.dropped_pixels;
        continue;
      }
      const double z = zbuf[i] + (options.noise_sigma > 0 ? noise(rng) : 0.0);
      dz[u] = z > 0 ? static_cast<float>(z) : nan;
    }
  }
  return out;
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up) {
  const Eigen::Vector3d fwd = target - eye;
  if (fwd.norm() < 1e-12)
    throw InputError::field("lookAt", "eye, target", "distinct points", "the same point");
  const Eigen::Vector3d z = fwd.normalized();
  Eigen::Vector3d x = z.cross(up);  // camera x (right) = forward x up, since y (down) = -up
  if (x.norm() < 1e-9)
    throw InputError::field("lookAt", "up", "a direction not parallel to the viewing direction",
                            "parallel");
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = eye;
  return X;
}

}  // namespace baseplan::perception
