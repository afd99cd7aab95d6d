#include "baseplan/perception/tray_localizer.h"

#include <Eigen/SVD>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"

namespace baseplan::perception {

std::string TrayLocalizerOptions::validate() const {
  if (max_iterations < 1)
    return "max_iterations must be >= 1, got " + std::to_string(max_iterations);
  if (const std::string e = image_refine.validate(); !e.empty()) return "image_refine: " + e;
  return "";
}

Eigen::Matrix3d averageRotations(const std::vector<Eigen::Matrix3d>& rotations) {
  if (rotations.empty())
    throw InputError::field("averageRotations", "rotations", "at least one rotation", "none");
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const auto& R : rotations) sum += R;
  // Closest rotation to the sum in the Frobenius norm: U diag(1, 1, det(U V^T)) V^T.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

TrayLocalizer::TrayLocalizer(std::map<int, TrayTag> tags, const TrayLocalizerOptions& options)
    : tags_(std::move(tags)), options_(options) {
  if (tags_.empty()) throw InputError::field("TrayLocalizer", "tags", "at least one tag", "none");
  for (const auto& [id, tag] : tags_)
    if (!(tag.size > 0))
      throw InputError::field("TrayLocalizer", "tags[" + std::to_string(id) + "].size", "> 0 [m]",
                              std::to_string(tag.size));
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field("TrayLocalizer", "options", "valid options", e);
}

TrayLocalization TrayLocalizer::localize(const std::vector<TagDetection>& detections,
                                         const CameraIntrinsics& intrinsics,
                                         const Eigen::Isometry3d& X_BaseCamera,
                                         const Eigen::Isometry3d& X_MapBase,
                                         const cv::Mat& image) const {
  TrayLocalization out;
  if (detections.empty()) {
    out.status = TrayLocalization::Status::NoTagFound;
    out.message = "no tag detected";
    return out;
  }
  std::vector<Eigen::Isometry3d> estimates;
  std::string unusable;  // "tag 5: why; ..."
  for (const auto& d : detections) {
    const auto it = tags_.find(d.id);
    if (it == tags_.end()) {
      out.unknown_ids.push_back(d.id);
      continue;
    }
    TagPoseOptions po;
    po.tag_size = it->second.size;
    po.refine = options_.refine;
    po.max_iterations = options_.max_iterations;
    po.refine_on_image = options_.refine_on_image;
    po.image_refine = options_.image_refine;
    // A detection is data: one whose corners give no pose in front of the camera (a false or
    // degenerate quadrilateral) is skipped, not an error of the whole image.
    try {
      TagPose pose = image.empty() ? estimateTagPose(d, intrinsics, po)
                                   : estimateTagPose(d, intrinsics, po, image);
      out.tag_poses.push_back(std::move(pose));
    } catch (const InputError& e) {
      out.unusable_ids.push_back(d.id);
      unusable += (unusable.empty() ? "tag " : "; tag ") + std::to_string(d.id) + ": " + e.what();
      continue;
    }
    estimates.push_back(out.tag_poses.back().X_CameraTag * it->second.X_TagTray);
  }
  std::ostringstream unknown;
  for (size_t i = 0; i < out.unknown_ids.size(); ++i)
    unknown << (i ? ", " : "") << out.unknown_ids[i];
  if (estimates.empty() && !out.unusable_ids.empty()) {
    out.status = TrayLocalization::Status::NoUsablePose;
    out.message = "no usable pose of the tray's tags (" + unusable + ")";
    return out;
  }
  if (estimates.empty()) {
    out.status = TrayLocalization::Status::UnknownTagId;
    out.message = "none of the detected tag ids (" + unknown.str() + ") belongs to this tray";
    return out;
  }
  std::vector<Eigen::Matrix3d> rotations;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const auto& X : estimates) {
    rotations.push_back(X.linear());
    t += X.translation();
  }
  out.X_CameraTray.linear() = averageRotations(rotations);
  out.X_CameraTray.translation() = t / static_cast<double>(estimates.size());
  for (const auto& X : estimates) {
    out.max_position_spread = std::max(out.max_position_spread,
                                       (X.translation() - out.X_CameraTray.translation()).norm());
    out.max_angle_spread =
        std::max(out.max_angle_spread, rotationDistance(X.linear(), out.X_CameraTray.linear()));
  }
  out.X_BaseTray = X_BaseCamera * out.X_CameraTray;
  out.X_MapTray = X_MapBase * out.X_BaseTray;
  out.status = TrayLocalization::Status::Ok;
  std::ostringstream msg;
  msg << "tray from " << estimates.size() << " tag(s)";
  if (!out.unknown_ids.empty()) msg << "; ignored other ids: " << unknown.str();
  if (!unusable.empty()) msg << "; skipped " << unusable;
  out.message = msg.str();
  return out;
}

const char* toString(TrayLocalization::Status status) {
  switch (status) {
    case TrayLocalization::Status::Ok:
      return "ok";
    case TrayLocalization::Status::NoTagFound:
      return "no_tag_found";
    case TrayLocalization::Status::UnknownTagId:
      return "unknown_tag_id";
    case TrayLocalization::Status::NoUsablePose:
      return "no_usable_pose";
  }
  return "?";
}

}  // namespace baseplan::perception
