#include "baseplan/perception/tag_image_refine.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/perception/tag_pose.h"
#include "tag36h11_code.h"

namespace baseplan::perception {
namespace {

inline double scalar(double x) { return x; }
template <int N>
double scalar(const ceres::Jet<double, N>& x) {
  return x.a;
}

// The tag's code image: W x W cells (the white outer cell included), 0 = black, 1 = white, white
// beyond.
struct TagCode {
  int width = 0;  // cells
  std::vector<double> cells;
  double cell_size = 0;  // [m]

  double value(int row, int col) const {
    if (row < 0 || col < 0 || row >= width || col >= width) return 1.0;
    return cells[static_cast<size_t>(row) * width + col];
  }

  // The code convolved with an isotropic Gaussian of standard deviation s [cells], at cell
  // coordinates (cu, cv). A 5 x 5 window of cells around the point; the mass outside it counts as
  // white (s is a fraction of a cell, so it is < 1e-6 of the total there).
  template <typename T>
  T blurred(const T& cu, const T& cv, const T& s) const {
    constexpr int kWindow = 5;
    const int c0 = static_cast<int>(std::floor(scalar(cu))) - kWindow / 2;
    const int r0 = static_cast<int>(std::floor(scalar(cv))) - kWindow / 2;
    const T inv = T(1) / (T(std::sqrt(2.0)) * s);
    // Probability mass of the Gaussian in cell column c0 + i (bx) and row r0 + j (by).
    T ex[kWindow + 1], ey[kWindow + 1];
    for (int k = 0; k <= kWindow; ++k) {
      ex[k] = erf((cu - T(c0 + k)) * inv);
      ey[k] = erf((cv - T(r0 + k)) * inv);
    }
    T bx[kWindow], by[kWindow];
    T sum_x = T(0), sum_y = T(0);
    for (int k = 0; k < kWindow; ++k) {
      bx[k] = T(0.5) * (ex[k] - ex[k + 1]);
      by[k] = T(0.5) * (ey[k] - ey[k + 1]);
      sum_x += bx[k];
      sum_y += by[k];
    }
    T v = T(1) - sum_x * sum_y;  // outside the window: white
    for (int j = 0; j < kWindow; ++j) {
      T row = T(0);
      for (int i = 0; i < kWindow; ++i) row += T(value(r0 + j, c0 + i)) * bx[i];
      v += row * by[j];
    }
    return v;
  }

  // Cell coordinates of the point where the ray d (camera frame, z = 1) meets the tag plane of the
  // pose (aa: angle-axis, t: translation of X_CameraTag).
  template <typename T>
  void cellOf(const T* aa, const T* t, const Eigen::Vector3d& d, T* cu, T* cv) const {
    T R[9];
    ceres::AngleAxisToRotationMatrix(aa, R);  // column-major: R[3c + r]
    const T nd = R[6] * d.x() + R[7] * d.y() + R[8] * d.z();
    const T nt = R[6] * t[0] + R[7] * t[1] + R[8] * t[2];
    const T lambda = nt / nd;
    const T P[3] = {lambda * d.x() - t[0], lambda * d.y() - t[1], lambda * d.z() - t[2]};
    const T x = R[0] * P[0] + R[1] * P[1] + R[2] * P[2];  // tag frame, x right [m]
    const T y = R[3] * P[0] + R[4] * P[1] + R[5] * P[2];  // tag frame, y up [m]
    *cu = x / cell_size + T(0.5 * width);
    *cv = T(0.5 * width) - y / cell_size;
  }
};

TagCode loadCode(int id, double tag_size) {
  const Tag36h11Code printed = tag36h11Code(id, "refineTagPoseOnImage", "tag_id");
  TagCode code;
  code.width = printed.cells.cols;
  code.cell_size = tag_size / printed.width_at_border;
  code.cells.resize(static_cast<size_t>(code.width) * code.width);
  for (int r = 0; r < code.width; ++r)
    for (int c = 0; c < code.width; ++c)
      code.cells[static_cast<size_t>(r) * code.width + c] =
          printed.cells.at<uint8_t>(r, c) > 127 ? 1.0 : 0.0;
  return code;
}

// Gauss-Hermite nodes and weights (weights / sqrt(pi)) for the integral of f against a Gaussian.
constexpr int kNodes = 5;
constexpr double kNode[kNodes] = {-2.0201828704560856, -0.9585724646138185, 0.0, 0.9585724646138185,
                                  2.0201828704560856};
constexpr double kWeight[kNodes] = {0.011257411327720691, 0.22207592200561266, 0.5333333333333333,
                                    0.22207592200561266, 0.011257411327720691};

// Residual of one pixel: parameters angle-axis (3), translation (3) of X_CameraTag, grey levels
// (black, white) and the log of the image blur [px].
//
// The image is blurred by an isotropic Gaussian of `blur` px; on the tag plane that is a Gaussian
// of covariance blur^2 J J^T [cells^2], J the pixel-to-cell Jacobian there, anisotropic when the
// tag is seen obliquely. It is applied as an isotropic Gaussian of the smaller eigenvalue (closed
// form, TagCode::blurred) convolved along the major axis with a 1D Gaussian of the rest
// (Gauss-Hermite quadrature, symmetric, so it does not shift edges).
struct PixelResidual {
  const TagCode* code;
  Eigen::Vector3d ray;  // the pixel's ray, z = 1
  double grey;
  // Shape of J J^T [cells^2 / px^2] at the initial pose (a refinement moves the tag by a fraction
  // of a pixel, which leaves it unchanged): eigenvalues and the major axis.
  double minor = 0, major = 0;
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();

  PixelResidual(const TagCode* c, const Eigen::Vector3d& r, double g, const double* aa,
                const double* t, double fx, double fy)
      : code(c), ray(r), grey(g) {
    double c0[2], cx[2], cy[2];
    constexpr double h = 1e-3;  // [px]
    code->cellOf(aa, t, ray, &c0[0], &c0[1]);
    code->cellOf(aa, t, Eigen::Vector3d(ray + Eigen::Vector3d(h / fx, 0, 0)), &cx[0], &cx[1]);
    code->cellOf(aa, t, Eigen::Vector3d(ray + Eigen::Vector3d(0, h / fy, 0)), &cy[0], &cy[1]);
    Eigen::Matrix2d J;
    J << (cx[0] - c0[0]) / h, (cy[0] - c0[0]) / h, (cx[1] - c0[1]) / h, (cy[1] - c0[1]) / h;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(J * J.transpose());
    minor = std::max(eig.eigenvalues()(0), 0.0);
    major = std::max(eig.eigenvalues()(1), minor);
    axis = eig.eigenvectors().col(1);
  }

  template <typename T>
  bool operator()(const T* aa, const T* t, const T* levels, const T* log_blur, T* r) const {
    T cu, cv;
    code->cellOf(aa, t, ray, &cu, &cv);
    const T blur = exp(log_blur[0]);
    const T s_iso = blur * std::sqrt(minor);
    T value;
    if (major - minor < 1e-3 * major) {
      value = code->blurred(cu, cv, s_iso);
    } else {
      const T s_rest = blur * std::sqrt(2.0 * (major - minor));
      value = T(0);
      for (int k = 0; k < kNodes; ++k) {
        const T d = s_rest * kNode[k];
        value += kWeight[k] * code->blurred(cu + d * axis.x(), cv + d * axis.y(), s_iso);
      }
    }
    r[0] = T(grey) - (levels[0] + (levels[1] - levels[0]) * value);
    return true;
  }
};

Eigen::Isometry3d poseOf(const double* aa, const double* t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d a(aa[0], aa[1], aa[2]);
  if (a.norm() > 0) X.linear() = Eigen::AngleAxisd(a.norm(), a / a.norm()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return X;
}

}  // namespace

std::string TagImageRefineOptions::validate() const {
  std::ostringstream s;
  if (!(inner_margin >= 0 && inner_margin < 3))
    s << "inner_margin must be in [0, 3) [cells], got " << inner_margin;
  else if (!(initial_blur > 0 && initial_blur < 10))
    s << "initial_blur must be in (0, 10) [px], got " << initial_blur;
  else if (!(huber_scale > 0) || !std::isfinite(huber_scale))
    s << "huber_scale must be > 0 [grey levels], got " << huber_scale;
  else if (max_iterations < 1)
    s << "max_iterations must be >= 1, got " << max_iterations;
  else if (min_pixels < 9)
    s << "min_pixels must be >= 9, got " << min_pixels;
  else if (max_pixels < min_pixels)
    s << "max_pixels must be >= min_pixels (" << min_pixels << "), got " << max_pixels;
  else if (!(max_corner_shift > 0))
    s << "max_corner_shift must be > 0 [px], got " << max_corner_shift;
  else if (!(min_contrast >= 0) || !std::isfinite(min_contrast))
    s << "min_contrast must be >= 0 [grey levels], got " << min_contrast;
  return s.str();
}

TagImageRefinement refineTagPoseOnImage(const cv::Mat& grey, int tag_id, double tag_size,
                                        const Eigen::Isometry3d& X_CameraTag_initial,
                                        const CameraIntrinsics& K,
                                        const TagImageRefineOptions& options) {
  const std::string src = "refineTagPoseOnImage";
  if (grey.empty()) throw InputError::field(src, "image", "a non-empty image", "an empty image");
  if (grey.type() != CV_8UC1)
    throw InputError::field(src, "image", "CV_8UC1 grey",
                            "OpenCV type " + std::to_string(grey.type()));
  if (const std::string e = K.validate(); !e.empty())
    throw InputError::field(src, "intrinsics", "valid intrinsics", e);
  if (grey.cols != K.width || grey.rows != K.height)
    throw InputError::field(
        src, "image",
        "the intrinsics' size " + std::to_string(K.width) + "x" + std::to_string(K.height),
        std::to_string(grey.cols) + "x" + std::to_string(grey.rows));
  if (!(tag_size > 0) || !std::isfinite(tag_size))
    throw InputError::field(src, "tag_size", "> 0 [m]", std::to_string(tag_size));
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field(src, "options", "valid options", e);
  const TagCode code = loadCode(tag_id, tag_size);
  const double half = 0.5 * code.width * code.cell_size;
  if (!(X_CameraTag_initial.translation().z() > 0))
    throw InputError::field(src, "X_CameraTag_initial", "a tag in front of the camera (z > 0)",
                            "z = " + std::to_string(X_CameraTag_initial.translation().z()));

  TagImageRefinement out;
  out.X_CameraTag = X_CameraTag_initial;
  // Initial parameters.
  const Eigen::AngleAxisd aa0(X_CameraTag_initial.linear());
  const Eigen::Vector3d a0 = aa0.angle() * aa0.axis();
  double aa[3] = {a0.x(), a0.y(), a0.z()};
  double t[3] = {X_CameraTag_initial.translation().x(), X_CameraTag_initial.translation().y(),
                 X_CameraTag_initial.translation().z()};
  const double px_per_cell = K.fx * code.cell_size / t[2];
  double log_blur = std::log(options.initial_blur);

  // The pixels: inside the projected code square, mapped at least inner_margin cells inside it.
  double u_min = K.width, u_max = -1, v_min = K.height, v_max = -1;
  for (const double sx : {-half, half})
    for (const double sy : {-half, half}) {
      const Eigen::Vector3d p = X_CameraTag_initial * Eigen::Vector3d(sx, sy, 0);
      if (!(p.z() > 0))
        throw InputError::field(src, "X_CameraTag_initial", "the whole tag in front of the camera",
                                "a corner at z = " + std::to_string(p.z()));
      const Eigen::Vector2d uv = K.project(p);
      u_min = std::min(u_min, uv.x()), u_max = std::max(u_max, uv.x());
      v_min = std::min(v_min, uv.y()), v_max = std::max(v_max, uv.y());
    }
  const int x0 = std::max(0, static_cast<int>(std::floor(u_min)));
  const int x1 = std::min(K.width - 1, static_cast<int>(std::ceil(u_max)));
  const int y0 = std::max(0, static_cast<int>(std::floor(v_min)));
  const int y1 = std::min(K.height - 1, static_cast<int>(std::ceil(v_max)));
  // Every k-th pixel of a large tag (the box holds the tag's pixels and about as many more).
  const double box = std::max(0, x1 - x0 + 1) * std::max(0, y1 - y0 + 1) / 2.0;
  const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(box / options.max_pixels))));
  std::vector<PixelResidual> pixels;
  double black_sum = 0, white_sum = 0;
  int black_n = 0, white_n = 0;
  const double lo = options.inner_margin, hi = code.width - options.inner_margin;
  for (int y = y0; y <= y1; y += step)
    for (int x = x0; x <= x1; x += step) {
      const Eigen::Vector3d ray((x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.0);
      double cu, cv;
      code.cellOf(aa, t, ray, &cu, &cv);
      if (!(cu >= lo && cu <= hi && cv >= lo && cv <= hi)) continue;
      const double g = grey.at<uint8_t>(y, x);
      pixels.emplace_back(&code, ray, g, aa, t, K.fx, K.fy);
      const double v = code.blurred(cu, cv, options.initial_blur / px_per_cell);
      if (v < 0.05) black_sum += g, ++black_n;
      if (v > 0.95) white_sum += g, ++white_n;
    }
  out.pixels = static_cast<int>(pixels.size());
  if (out.pixels < options.min_pixels || black_n == 0 || white_n == 0) {
    out.status = TagImageRefinement::Status::TooFewPixels;
    out.message = "tag " + std::to_string(tag_id) + ": " + std::to_string(out.pixels) +
                  " usable pixels in the image (at least " + std::to_string(options.min_pixels) +
                  " with black and white ones needed)";
    return out;
  }
  double levels[2] = {black_sum / black_n, white_sum / white_n};

  ceres::Problem problem;
  for (const PixelResidual& p : pixels)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PixelResidual, 1, 3, 3, 2, 1>(new PixelResidual(p)),
        new ceres::HuberLoss(options.huber_scale), aa, t, levels, &log_blur);
  auto rms = [&] {
    double sum = 0;
    for (const PixelResidual& p : pixels) {
      double r;
      p(aa, t, levels, &log_blur, &r);
      sum += r * r;
    }
    return std::sqrt(sum / pixels.size());
  };
  out.initial_rms_residual = rms();
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.rms_residual = rms();
  out.black = levels[0];
  out.white = levels[1];
  out.blur_px = std::exp(log_blur);
  const Eigen::Isometry3d X = poseOf(aa, t);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d c = tagCorner(k, tag_size);
    const Eigen::Vector3d p = X * c;
    const double shift = p.z() > 0 ? (K.project(p) - K.project(X_CameraTag_initial * c)).norm()
                                   : std::numeric_limits<double>::infinity();
    out.max_corner_shift = std::max(out.max_corner_shift, shift);
  }
  std::ostringstream msg;
  msg << "tag " << tag_id << ": " << out.pixels << " pixels, rms " << out.initial_rms_residual
      << " -> " << out.rms_residual << " grey levels, blur " << out.blur_px << " px";
  if (!summary.IsSolutionUsable() || summary.termination_type == ceres::NO_CONVERGENCE ||
      !X.matrix().allFinite()) {
    out.status = TagImageRefinement::Status::NotConverged;
    msg << "; not converged (" << summary.message << "), initial pose kept";
  } else if (!(out.white - out.black >= options.min_contrast)) {
    out.status = TagImageRefinement::Status::LowContrast;
    msg << "; contrast " << out.white - out.black << " grey levels (less than "
        << options.min_contrast << "): no tag there, initial pose kept";
  } else if (!(out.max_corner_shift <= options.max_corner_shift)) {
    out.status = TagImageRefinement::Status::MovedTooFar;
    msg << "; a corner moved " << out.max_corner_shift << " px (more than "
        << options.max_corner_shift << "), initial pose kept";
  } else {
    out.status = TagImageRefinement::Status::Refined;
    out.X_CameraTag = X;
  }
  out.message = msg.str();
  return out;
}

const char* toString(TagImageRefinement::Status status) {
  switch (status) {
    case TagImageRefinement::Status::Refined:
      return "refined";
    case TagImageRefinement::Status::TooFewPixels:
      return "too_few_pixels";
    case TagImageRefinement::Status::NotConverged:
      return "not_converged";
    case TagImageRefinement::Status::MovedTooFar:
      return "moved_too_far";
    case TagImageRefinement::Status::LowContrast:
      return "low_contrast";
  }
  return "?";
}

}  // namespace baseplan::perception
