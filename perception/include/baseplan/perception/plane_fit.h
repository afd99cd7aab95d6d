#pragma once
// Dominant plane of a point set by RANSAC (PCL's SACSegmentation inside; no PCL types here),
// optionally constrained to be perpendicular to a given axis, with a least-squares refit on the
// inliers. Used for the tray floor / table and by the cuboid fitter.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace baseplan::perception {

struct PlaneFitOptions {
  double distance_threshold = 0.01;  ///< RANSAC inlier distance [m]
  int max_iterations = 1000;         ///< RANSAC iterations
  bool refine = true;  ///< least-squares refit on the inliers (PCL optimizeCoefficients)
  /// When non-zero, only planes whose normal is within `max_axis_angle` of this axis are accepted
  /// (PCL SACMODEL_PERPENDICULAR_PLANE: the plane is perpendicular to the axis).
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  double max_axis_angle = 0.17;  ///< [rad] (about 10 degrees)
  /// The returned normal points to the side of the plane that holds this point (e.g. the camera
  /// origin: the normal of a floor then points up, towards the camera).
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
  std::string validate() const;
};

struct PlaneFitResult {
  bool found = false;
  /// Plane a x + b y + c z + d = 0 with (a, b, c) a unit normal oriented towards options.viewpoint.
  Eigen::Vector4d coefficients = Eigen::Vector4d::Zero();
  std::vector<int> inliers;  ///< indices into the input points (finite points only)
  std::string message;
  Eigen::Vector3d normal() const { return coefficients.head<3>(); }
  /// Signed distance of p to the plane, positive on the normal's side [m].
  double distance(const Eigen::Vector3d& p) const {
    return coefficients.head<3>().dot(p) + coefficients[3];
  }
};

/// Fits the dominant plane of `points` (any frame; NaN points are skipped). Deterministic (PCL's
/// RANSAC uses a fixed seed). found = false with a message when fewer than 3 finite points or no
/// plane is found. Throws InputError on invalid options.
PlaneFitResult fitPlane(const std::vector<Eigen::Vector3f>& points,
                        const PlaneFitOptions& options = {});

/// A frame on the plane: z along the plane's normal, origin the projection of `origin_hint` onto
/// the plane, x along the projection of `x_hint` (or any direction if that is parallel to z).
/// Returns X_PointsPlane (the plane frame in the frame of the points).
Eigen::Isometry3d planeFrame(const Eigen::Vector4d& coefficients,
                             const Eigen::Vector3d& origin_hint,
                             const Eigen::Vector3d& x_hint = Eigen::Vector3d::UnitX());

}  // namespace baseplan::perception
