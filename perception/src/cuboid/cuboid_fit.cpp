#include "baseplan/perception/cuboid_fit.h"

#include <ceres/ceres.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "baseplan/common/error.h"
#include "baseplan/perception/depth_image.h"
#include "baseplan/perception/plane_fit.h"
#include "baseplan/perception/point_cloud.h"

namespace baseplan::perception {

namespace {

// Signed distance of a floor-frame point (x, y) to the boundary of the rectangle with centre
// (p[0], p[1]), yaw p[2] and side lengths p[3], p[4]: positive outside, negative inside.
template <typename T>
T rectangleSdf(const T* p, double x, double y) {
  const T dx = T(x) - p[0], dy = T(y) - p[1];
  const T c = cos(p[2]), s = sin(p[2]);
  T lx = c * dx + s * dy, ly = -s * dx + c * dy;
  if (lx < T(0)) lx = -lx;
  if (ly < T(0)) ly = -ly;
  const T qx = lx - p[3] / T(2), qy = ly - p[4] / T(2);
  if (qx > T(0) && qy > T(0)) return sqrt(qx * qx + qy * qy + T(1e-12));
  return qx > qy ? qx : qy;
}

// Points on the footprint outline or on the side faces: distance to the side faces.
struct SideResidual {
  double x, y;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = rectangleSdf(p, x, y);
    return true;
  }
};

// Points on the top face: distance to the top plane z = h (p[5]).
struct TopResidual {
  double z;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = T(z) - p[5];
    return true;
  }
};

double wrapHalfPi(double a) {  // to (-pi/2, pi/2]
  while (a > M_PI / 2) a -= M_PI;
  while (a <= -M_PI / 2) a += M_PI;
  return a;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

}  // namespace

std::string CuboidFitOptions::validate() const {
  auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!(crop_margin >= 0)) return "crop_margin: expected >= 0, got " + std::to_string(crop_margin);
  if (!positive(max_height))
    return "max_height: expected positive, got " + std::to_string(max_height);
  if (!positive(floor_search_height)) return "floor_search_height: expected positive";
  if (!positive(floor_threshold)) return "floor_threshold: expected positive";
  if (min_floor_points < 3) return "min_floor_points: expected >= 3";
  if (!positive(min_object_height)) return "min_object_height: expected positive";
  if (!positive(edge_height_step)) return "edge_height_step: expected positive";
  if (min_segment_pixels < 3) return "min_segment_pixels: expected >= 3";
  if (!positive(top_band)) return "top_band: expected positive";
  if (!(min_top_fraction > 0 && min_top_fraction <= 1))
    return "min_top_fraction: expected in (0, 1], got " + std::to_string(min_top_fraction);
  if (!positive(attach_margin)) return "attach_margin: expected positive";
  if (normal_step < 1) return "normal_step: expected >= 1, got " + std::to_string(normal_step);
  if (!(max_flat_tilt > 0 && max_flat_tilt < M_PI / 2))
    return "max_flat_tilt: expected in (0, pi/2)";
  if (!positive(huber_delta)) return "huber_delta: expected positive";
  if (max_refine_iterations < 1) return "max_refine_iterations: expected >= 1";
  return {};
}

CuboidFitResult fitCuboids(const cv::Mat& depth, const CameraIntrinsics& K,
                           const Eigen::Isometry3d& X_TrayCamera,
                           const Eigen::Vector2d& tray_inner_size, const CuboidFitOptions& opt) {
  if (auto e = opt.validate(); !e.empty()) throw InputError("fitCuboids: options." + e);
  if (!(tray_inner_size.array() > 2 * opt.crop_margin).all())
    throw InputError::field(
        "fitCuboids", "tray_inner_size", "two sizes larger than twice crop_margin",
        std::to_string(tray_inner_size.x()) + " x " + std::to_string(tray_inner_size.y()));
  checkDepthImage(depth, K, "fitCuboids");
  const int W = K.width, H = K.height;
  const size_t N = static_cast<size_t>(W) * H;
  CuboidFitResult result;

  // 1. Points in the tray frame, cropped to the interior.
  const std::vector<Eigen::Vector3f> p_T = backProjectDepth(depth, K, X_TrayCamera);
  std::vector<char> cropped(N, 0);
  const double hx = tray_inner_size.x() / 2 - opt.crop_margin,
               hy = tray_inner_size.y() / 2 - opt.crop_margin;
  std::vector<Eigen::Vector3f> floor_candidates;
  for (size_t i = 0; i < N; ++i) {
    const Eigen::Vector3f& p = p_T[i];
    if (!std::isfinite(p.z()) || std::abs(p.x()) > hx || std::abs(p.y()) > hy ||
        p.z() > opt.max_height || p.z() < -0.05)
      continue;
    cropped[i] = 1;
    ++result.cropped_points;
    if (std::abs(p.z()) < opt.floor_search_height) floor_candidates.push_back(p);
  }
  if (result.cropped_points == 0) {
    result.status = CuboidFitStatus::kNoPoints;
    result.message = "no valid depth inside the tray crop";
    return result;
  }

  // 2. Floor plane (perpendicular to the tray z), or z = 0 when the floor is hidden.
  if (static_cast<int>(floor_candidates.size()) >= opt.min_floor_points) {
    PlaneFitOptions popt;
    popt.distance_threshold = opt.floor_threshold;
    popt.axis = Eigen::Vector3d::UnitZ();
    popt.viewpoint = Eigen::Vector3d(0, 0, 10);
    popt.max_iterations = 200;
    const PlaneFitResult plane = fitPlane(floor_candidates, popt);
    if (plane.found && static_cast<int>(plane.inliers.size()) >= opt.min_floor_points) {
      result.floor_plane_Tray = plane.coefficients;
      result.floor_fitted = true;
      result.floor_inliers = static_cast<int>(plane.inliers.size());
    }
  }
  const Eigen::Isometry3d X_TrayFloor =
      planeFrame(result.floor_plane_Tray, Eigen::Vector3d::Zero());
  const Eigen::Isometry3f X_FloorTray = X_TrayFloor.inverse().cast<float>();
  const Eigen::Isometry3d X_FloorCamera = X_TrayFloor.inverse() * X_TrayCamera;

  // 3. Object pixels and region growing on the pixel grid.
  std::vector<Eigen::Vector3f> p_F(
      N, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  std::vector<char> object(N, 0);
  for (size_t i = 0; i < N; ++i) {
    if (!cropped[i]) continue;
    p_F[i] = X_FloorTray * p_T[i];
    if (p_F[i].z() >= opt.min_object_height) {
      object[i] = 1;
      ++result.object_points;
    }
  }
  // Flat pixels: the local surface normal (central differences over +-normal_step pixels) is within
  // max_flat_tilt of the floor normal. Only flat pixels seed segments: side faces of touching boxes
  // are coplanar and would otherwise join them.
  std::vector<char> flat(N, 0);
  const int k = opt.normal_step;
  const float cos_flat = static_cast<float>(std::cos(opt.max_flat_tilt));
  for (int v = k; v < H - k; ++v)
    for (int u = k; u < W - k; ++u) {
      const int i = v * W + u;
      if (!object[i]) continue;
      const int l = i - k, r = i + k, t = i - k * W, b = i + k * W;
      if (!object[l] || !object[r] || !object[t] || !object[b]) continue;
      const Eigen::Vector3f n = (p_F[r] - p_F[l]).cross(p_F[b] - p_F[t]);
      const float len = n.norm();
      if (len > 0 && std::abs(n.z()) >= cos_flat * len) flat[i] = 1;
    }
  // Region growing over flat pixels: 4-neighbours join when their heights differ by <
  // edge_height_step.
  std::vector<int> label(N, -1);
  std::vector<std::vector<int>> segments;
  std::deque<int> queue;
  for (size_t seed = 0; seed < N; ++seed) {
    if (!flat[seed] || label[seed] >= 0) continue;
    const int id = static_cast<int>(segments.size());
    segments.emplace_back();
    queue.assign(1, static_cast<int>(seed));
    label[seed] = id;
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop_front();
      segments.back().push_back(i);
      const int u = i % W, v = i / W;
      const int nb[4][2] = {{u - 1, v}, {u + 1, v}, {u, v - 1}, {u, v + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= W || q[1] < 0 || q[1] >= H) continue;
        const int j = q[1] * W + q[0];
        if (!flat[j] || label[j] >= 0) continue;
        if (std::abs(p_F[j].z() - p_F[i].z()) >= opt.edge_height_step) continue;
        label[j] = id;
        queue.push_back(j);
      }
    }
  }
  // Segments too small to be a top face are dropped. The other object pixels (side faces, edges,
  // gaps) join the segment whose seed footprint (min-area rectangle of its flat pixels in the floor
  // plane) they lie deepest inside, within attach_margin, and not above its top face: assigning by
  // footprint keeps a side face that continues across two touching boxes apart.
  std::vector<int> top_count(segments.size());
  struct Seed {
    double cx, cy, c, s, hx, hy, top;
  };
  std::vector<Seed> seeds(segments.size());
  for (size_t s = 0; s < segments.size(); ++s) {
    top_count[s] = static_cast<int>(segments[s].size());
    if (top_count[s] < opt.min_segment_pixels) {
      for (int i : segments[s]) label[static_cast<size_t>(i)] = -1;
      segments[s].clear();
      continue;
    }
    std::vector<cv::Point2f> xy;
    double top = -1e9;
    for (int i : segments[s]) {
      xy.emplace_back(p_F[static_cast<size_t>(i)].x(), p_F[static_cast<size_t>(i)].y());
      top = std::max(top, double(p_F[static_cast<size_t>(i)].z()));
    }
    const cv::RotatedRect r = cv::minAreaRect(xy);
    const double a = r.angle * M_PI / 180.0;
    seeds[s] = {r.center.x,         r.center.y,          std::cos(a), std::sin(a),
                r.size.width / 2.0, r.size.height / 2.0, top};
  }
  for (size_t i = 0; i < N; ++i) {
    if (!object[i] || label[i] >= 0) continue;
    int best = -1;
    double best_sdf = opt.attach_margin;
    for (size_t s = 0; s < segments.size(); ++s) {
      if (segments[s].empty() || p_F[i].z() > seeds[s].top + opt.top_band) continue;
      const Seed& q = seeds[s];
      const double dx = p_F[i].x() - q.cx, dy = p_F[i].y() - q.cy;
      const double lx = std::abs(q.c * dx + q.s * dy) - q.hx,
                   ly = std::abs(-q.s * dx + q.c * dy) - q.hy;
      const double sdf = (lx > 0 && ly > 0) ? std::hypot(lx, ly) : std::max(lx, ly);
      if (sdf < best_sdf) {
        best_sdf = sdf;
        best = static_cast<int>(s);
      }
    }
    if (best >= 0) {
      label[i] = best;
      segments[static_cast<size_t>(best)].push_back(static_cast<int>(i));
    }
  }
  result.segment_count = static_cast<int>(segments.size());

  // 4. One box per large segment.
  const Eigen::Vector3d o_F = X_FloorCamera.translation();
  const Eigen::Matrix3d R_FC = X_FloorCamera.linear();
  for (size_t s = 0; s < segments.size(); ++s) {
    const std::vector<int>& seg = segments[s];
    if (top_count[s] < opt.min_segment_pixels) continue;
    std::vector<double> heights;  // of the flat seed pixels (the first top_count[s] of the segment)
    heights.reserve(static_cast<size_t>(top_count[s]));
    for (int k2 = 0; k2 < top_count[s]; ++k2)
      heights.push_back(p_F[static_cast<size_t>(seg[k2])].z());
    const double h0 = percentile(heights, 0.98);
    std::vector<double> top_h;
    for (double h : heights)
      if (std::abs(h - h0) < opt.top_band) top_h.push_back(h);
    const double h_top = percentile(top_h, 0.5);
    // A box's flat pixels are its top face, all at one height; a segment whose flat pixels mostly
    // lie below its top band is a slope (a tilted board, a floor seen from a wrong tray pose).
    if (static_cast<double>(top_h.size()) < opt.min_top_fraction * heights.size()) {
      ++result.sloped_segments;
      continue;
    }

    // Top-face mask (holes closed), its outer contour, and the contour pixels' rays cut at h_top.
    int u0 = W, u1 = 0, v0 = H, v1 = 0;
    for (int i : seg) {
      u0 = std::min(u0, i % W);
      u1 = std::max(u1, i % W);
      v0 = std::min(v0, i / W);
      v1 = std::max(v1, i / W);
    }
    const int pad = 2;
    cv::Mat mask = cv::Mat::zeros(v1 - v0 + 1 + 2 * pad, u1 - u0 + 1 + 2 * pad, CV_8UC1);
    std::vector<int> top_idx, side_idx;
    for (int i : seg) {
      if (std::abs(p_F[i].z() - h_top) < opt.top_band) {
        mask.at<uchar>(i / W - v0 + pad, i % W - u0 + pad) = 255;
        top_idx.push_back(i);
      } else {
        side_idx.push_back(i);
      }
    }
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.empty()) continue;
    const auto& outline = *std::max_element(
        contours.begin(), contours.end(),
        [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
    std::vector<cv::Point2f> outline_F;
    for (const cv::Point& c : outline) {
      const double u = c.x + u0 - pad, v = c.y + v0 - pad;
      const Eigen::Vector3d d = R_FC * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      if (std::abs(d.z()) < 1e-9) continue;
      const double t = (h_top - o_F.z()) / d.z();
      if (!(t > 0)) continue;
      const Eigen::Vector3d q = o_F + t * d;
      outline_F.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
    }
    if (outline_F.size() < 4) continue;
    const cv::RotatedRect rect = cv::minAreaRect(outline_F);
    double p[6] = {rect.center.x,
                   rect.center.y,
                   rect.angle * M_PI / 180.0,
                   std::max<double>(rect.size.width, 1e-3),
                   std::max<double>(rect.size.height, 1e-3),
                   h_top};

    // Ceres refinement on robust point-to-surface residuals.
    ceres::Problem problem;
    auto addSide = [&](double x, double y) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<SideResidual, 1, 6>(new SideResidual{x, y}),
          new ceres::HuberLoss(opt.huber_delta), p);
    };
    for (const cv::Point2f& q : outline_F) addSide(q.x, q.y);
    for (int i : side_idx) addSide(p_F[i].x(), p_F[i].y());
    const size_t top_step = std::max<size_t>(1, top_idx.size() / 3000);
    for (size_t k = 0; k < top_idx.size(); k += top_step)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<TopResidual, 1, 6>(new TopResidual{p_F[top_idx[k]].z()}),
          new ceres::HuberLoss(opt.huber_delta), p);
    if (opt.refine) {
      for (int k : {3, 4, 5}) problem.SetParameterLowerBound(p, k, 1e-3);
      ceres::Solver::Options so;
      so.linear_solver_type = ceres::DENSE_QR;
      so.max_num_iterations = opt.max_refine_iterations;
      so.num_threads = 1;
      ceres::Solver::Summary summary;
      ceres::Solve(so, &problem, &summary);
    }
    double ss = 0;
    int n = 0;
    for (const cv::Point2f& q : outline_F) {
      const double r = rectangleSdf(p, q.x, q.y);
      ss += r * r;
      ++n;
    }
    for (int i : side_idx) {
      const double r = rectangleSdf(p, p_F[i].x(), p_F[i].y());
      ss += r * r;
      ++n;
    }
    for (int i : top_idx) {
      const double r = p_F[i].z() - p[5];
      ss += r * r;
      ++n;
    }
    double sx = p[3], sy = p[4], yaw = p[2];
    if (sx < sy) {
      std::swap(sx, sy);
      yaw += M_PI / 2;
    }
    yaw = wrapHalfPi(yaw);
    FittedCuboid box;
    Eigen::Isometry3d X_FloorBox = Eigen::Isometry3d::Identity();
    X_FloorBox.translation() = Eigen::Vector3d(p[0], p[1], p[5] / 2);
    X_FloorBox.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    box.X_TrayBox = X_TrayFloor * X_FloorBox;
    box.size = Eigen::Vector3d(sx, sy, p[5]);
    box.point_count = static_cast<int>(seg.size());
    box.top_point_count = static_cast<int>(top_idx.size());
    box.rms_residual = std::sqrt(ss / std::max(n, 1));
    result.cuboids.push_back(box);
  }
  std::sort(result.cuboids.begin(), result.cuboids.end(),
            [](const FittedCuboid& a, const FittedCuboid& b) {
              const Eigen::Vector3d pa = a.X_TrayBox.translation(), pb = b.X_TrayBox.translation();
              return pa.x() != pb.x() ? pa.x() < pb.x() : pa.y() < pb.y();
            });
  if (result.cuboids.empty()) {
    result.status = CuboidFitStatus::kNoObjects;
    result.message = "no segment above the floor with at least " +
                     std::to_string(opt.min_segment_pixels) + " pixels (" +
                     std::to_string(result.object_points) + " object points)";
    if (result.sloped_segments > 0)
      result.message += "; " + std::to_string(result.sloped_segments) +
                        " sloped surface(s) refused: their flat pixels are not at one height, as "
                        "a box top's are (a tilted surface, or a wrong tray pose)";
  } else {
    result.status = CuboidFitStatus::kOk;
    result.message = std::to_string(result.cuboids.size()) + " boxes fitted";
  }
  if (!result.floor_fitted) result.message += "; floor not seen, assumed at tray z = 0";
  return result;
}

CuboidFitResult fitCuboidsOnDominantPlane(const cv::Mat& depth, const CameraIntrinsics& K,
                                          const Eigen::Vector2d& region_size,
                                          double plane_threshold, const CuboidFitOptions& options,
                                          Eigen::Isometry3d* X_FloorCamera_out) {
  checkDepthImage(depth, K, "fitCuboidsOnDominantPlane");
  const std::vector<Eigen::Vector3f> pts = backProjectValidDepth(depth, K);
  PlaneFitOptions popt;
  popt.distance_threshold = plane_threshold;
  const PlaneFitResult plane = fitPlane(pts, popt);
  if (!plane.found) {
    CuboidFitResult r;
    r.status = CuboidFitStatus::kNoPoints;
    r.message = "no dominant plane: " + plane.message;
    return r;
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : plane.inliers) centroid += pts[static_cast<size_t>(i)].cast<double>();
  centroid /= static_cast<double>(plane.inliers.size());
  const Eigen::Isometry3d X_CameraFloor =
      planeFrame(plane.coefficients, centroid, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d X_FloorCamera = X_CameraFloor.inverse();
  if (X_FloorCamera_out) *X_FloorCamera_out = X_FloorCamera;
  return fitCuboids(depth, K, X_FloorCamera, region_size, options);
}

const char* toString(CuboidFitStatus status) {
  switch (status) {
    case CuboidFitStatus::kOk:
      return "ok";
    case CuboidFitStatus::kNoPoints:
      return "no_points";
    case CuboidFitStatus::kNoObjects:
      return "no_objects";
  }
  return "?";
}

}  // namespace baseplan::perception
