#include "baseplan/perception/tag_pose.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <sstream>
#include <vector>

#include "baseplan/common/error.h"

namespace baseplan::perception {
namespace {

// Reprojection residual of one tag corner; parameters: angle-axis (3) and translation (3) of
// X_CameraTag.
struct CornerResidual {
  CornerResidual(const Eigen::Vector3d& p_T, const Eigen::Vector2d& uv, const CameraIntrinsics& K)
      : p_T_(p_T), uv_(uv), K_(K) {}
  template <typename T>
  bool operator()(const T* const aa, const T* const t, T* r) const {
    const T p[3] = {T(p_T_.x()), T(p_T_.y()), T(p_T_.z())};
    T q[3];
    ceres::AngleAxisRotatePoint(aa, p, q);
    for (int i = 0; i < 3; ++i) q[i] += t[i];
    r[0] = T(K_.fx) * q[0] / q[2] + T(K_.cx) - T(uv_.x());
    r[1] = T(K_.fy) * q[1] / q[2] + T(K_.cy) - T(uv_.y());
    return true;
  }
  Eigen::Vector3d p_T_;
  Eigen::Vector2d uv_;
  CameraIntrinsics K_;
};

double rmsError(const TagDetection& d, const CameraIntrinsics& K, const Eigen::Isometry3d& X,
                double size) {
  double sum = 0;
  for (int k = 0; k < 4; ++k)
    sum += (K.project(X * tagCorner(k, size)) - d.corners[k]).squaredNorm();
  return std::sqrt(sum / 4);
}

}  // namespace

std::string TagPoseOptions::validate() const {
  std::ostringstream s;
  if (!(tag_size > 0) || !std::isfinite(tag_size))
    s << "tag_size must be > 0 [m], got " << tag_size;
  else if (max_iterations < 1)
    s << "max_iterations must be >= 1, got " << max_iterations;
  else if (const std::string e = image_refine.validate(); !e.empty())
    s << "image_refine: " << e;
  return s.str();
}

Eigen::Vector3d tagCorner(int k, double size) {
  const double h = size / 2;
  static const int sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  return {sx[k & 3] * h, sy[k & 3] * h, 0};
}

TagPose estimateTagPose(const TagDetection& detection, const CameraIntrinsics& intrinsics,
                        const TagPoseOptions& options) {
  if (const std::string e = intrinsics.validate(); !e.empty())
    throw InputError::field("estimateTagPose", "intrinsics", "valid intrinsics", e);
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field("estimateTagPose", "options", "valid options", e);
  // SOLVEPNP_IPPE_SQUARE wants the object points (-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2,
  // -s/2): our corners 3, 2, 1, 0.
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (int k : {3, 2, 1, 0}) {
    const Eigen::Vector3d p = tagCorner(k, options.tag_size);
    object.emplace_back(p.x(), p.y(), p.z());
    image.emplace_back(detection.corners[k].x(), detection.corners[k].y());
  }
  const cv::Matx33d K(intrinsics.fx, 0, intrinsics.cx, 0, intrinsics.fy, intrinsics.cy, 0, 0, 1);
  // Both IPPE solutions (the planar ambiguity) and SQPnP's. OpenCV 4.6 can return IPPE's second
  // solution with a right translation but a wrong rotation (measured: rotation vector of norm 89),
  // so every candidate is scored here, refined, and the best kept.
  // A solver that refuses the corners (cv::Exception, e.g. degenerate corners) gives no candidate;
  // with none at all the detection has no pose (the InputError below).
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::solvePnPGeneric(object, image, K, cv::noArray(), rvecs, tvecs, false,
                        cv::SOLVEPNP_IPPE_SQUARE);
  } catch (const cv::Exception&) {
    rvecs.clear(), tvecs.clear();
  }
  try {  // SQPnP (globally optimal) as a further start: it covers OpenCV 4.6's broken IPPE branch.
    std::vector<cv::Mat> r2, t2;
    cv::solvePnPGeneric(object, image, K, cv::noArray(), r2, t2, false, cv::SOLVEPNP_SQPNP);
    rvecs.insert(rvecs.end(), r2.begin(), r2.end());
    tvecs.insert(tvecs.end(), t2.begin(), t2.end());
  } catch (const cv::Exception&) {
  }
  if (rvecs.size() != tvecs.size()) rvecs.resize(std::min(rvecs.size(), tvecs.size()));
  TagPose best;
  best.id = detection.id;
  bool have = false;
  for (size_t i = 0; i < rvecs.size(); ++i) {
    cv::Mat R_cv;
    cv::Rodrigues(rvecs[i], R_cv);
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = R_cv.at<double>(r, c);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R;
    X.translation() =
        Eigen::Vector3d(tvecs[i].at<double>(0), tvecs[i].at<double>(1), tvecs[i].at<double>(2));
    if (!(X.translation().z() > 0) || !X.matrix().allFinite()) continue;
    TagPose pose;
    pose.id = detection.id;
    pose.X_CameraTag = X;
    pose.ippe_rms_reprojection_error = rmsError(detection, intrinsics, X, options.tag_size);
    pose.rms_reprojection_error = pose.ippe_rms_reprojection_error;
    if (options.refine) {
      const Eigen::AngleAxisd aa0(R);
      const Eigen::Vector3d a0 = aa0.angle() * aa0.axis();
      double aa[3] = {a0.x(), a0.y(), a0.z()};
      double t[3] = {X.translation().x(), X.translation().y(), X.translation().z()};
      ceres::Problem problem;
      for (int k = 0; k < 4; ++k) {
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<CornerResidual, 2, 3, 3>(new CornerResidual(
                tagCorner(k, options.tag_size), detection.corners[k], intrinsics)),
            nullptr, aa, t);
      }
      ceres::Solver::Options so;
      so.linear_solver_type = ceres::DENSE_QR;
      so.max_num_iterations = options.max_iterations;
      so.logging_type = ceres::SILENT;
      ceres::Solver::Summary summary;
      ceres::Solve(so, &problem, &summary);
      Eigen::Isometry3d Xr = Eigen::Isometry3d::Identity();
      const Eigen::Vector3d a(aa[0], aa[1], aa[2]);
      if (a.norm() > 0)
        Xr.linear() = Eigen::AngleAxisd(a.norm(), a.normalized()).toRotationMatrix();
      Xr.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
      const double rms = rmsError(detection, intrinsics, Xr, options.tag_size);
      // Keep the refinement only when usable and not worse (it starts at the IPPE pose).
      if (summary.IsSolutionUsable() && Xr.translation().z() > 0 &&
          rms <= pose.ippe_rms_reprojection_error) {
        pose.X_CameraTag = Xr;
        pose.rms_reprojection_error = rms;
        pose.refined = true;
      }
    }
    if (!have || pose.rms_reprojection_error < best.rms_reprojection_error)
      best = pose, have = true;
  }
  if (!have)
    throw InputError::field("estimateTagPose", "detection",
                            "four corners of a square seen in front",
                            "corners without a pose in front of the camera");
  return best;
}

TagPose estimateTagPose(const TagDetection& detection, const CameraIntrinsics& intrinsics,
                        const TagPoseOptions& options, const cv::Mat& image) {
  TagPose pose = estimateTagPose(detection, intrinsics, options);
  if (!options.refine_on_image) return pose;
  pose.image_used = true;
  pose.image = refineTagPoseOnImage(image, detection.id, options.tag_size, pose.X_CameraTag,
                                    intrinsics, options.image_refine);
  pose.X_CameraTag = pose.image.X_CameraTag;
  return pose;
}

}  // namespace baseplan::perception
