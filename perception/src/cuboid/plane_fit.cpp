#include "baseplan/perception/plane_fit.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <cmath>
#include <memory>

#include "baseplan/common/error.h"

namespace baseplan::perception {

std::string PlaneFitOptions::validate() const {
  if (!(distance_threshold > 0))
    return "distance_threshold: expected positive, got " + std::to_string(distance_threshold);
  if (max_iterations < 1)
    return "max_iterations: expected >= 1, got " + std::to_string(max_iterations);
  if (!(max_axis_angle > 0 && max_axis_angle < M_PI / 2))
    return "max_axis_angle: expected in (0, pi/2), got " + std::to_string(max_axis_angle);
  if (!axis.allFinite() || !viewpoint.allFinite())
    return "axis, viewpoint: expected finite vectors";
  return {};
}

PlaneFitResult fitPlane(const std::vector<Eigen::Vector3f>& points,
                        const PlaneFitOptions& options) {
  if (auto e = options.validate(); !e.empty()) throw InputError("fitPlane: options." + e);
  PlaneFitResult result;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> index;  // cloud point -> input index
  cloud->reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) {
      cloud->push_back(pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z()));
      index.push_back(static_cast<int>(i));
    }
  if (cloud->size() < 3) {
    result.message = "fewer than 3 finite points (" + std::to_string(cloud->size()) + ")";
    return result;
  }
  // RANSAC on PCL's plane model, as pcl::SACSegmentation runs it (same model, seed, iterations
  // and probability), without the segmentation library: its start-up cost at every tool start
  // was larger than all the rest of the tool's libraries together.
  pcl::SampleConsensusModelPlane<pcl::PointXYZ>::Ptr model;
  if (options.axis.norm() > 0) {
    auto perpendicular =
        std::make_shared<pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>>(cloud);
    perpendicular->setAxis(options.axis.normalized().cast<float>());
    perpendicular->setEpsAngle(options.max_axis_angle);
    model = perpendicular;
  } else {
    model = std::make_shared<pcl::SampleConsensusModelPlane<pcl::PointXYZ>>(cloud);
  }
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, options.distance_threshold);
  ransac.setMaxIterations(options.max_iterations);
  pcl::Indices inliers;
  Eigen::VectorXf coeffs;
  if (ransac.computeModel()) {
    ransac.getInliers(inliers);
    ransac.getModelCoefficients(coeffs);
    if (options.refine && !inliers.empty()) {  // least-squares fit to the inliers, then re-select
      Eigen::VectorXf refined;
      model->optimizeModelCoefficients(inliers, coeffs, refined);
      coeffs = refined;
      model->selectWithinDistance(coeffs, options.distance_threshold, inliers);
    }
  }
  if (inliers.empty() || coeffs.size() != 4) {
    result.message = "RANSAC found no plane";
    return result;
  }
  Eigen::Vector4d c = coeffs.head<4>().cast<double>();
  c /= c.head<3>().norm();
  if (c.head<3>().dot(options.viewpoint) + c[3] < 0) c = -c;
  result.found = true;
  result.coefficients = c;
  result.inliers.reserve(inliers.size());
  for (int i : inliers) result.inliers.push_back(index[static_cast<size_t>(i)]);
  result.message = std::to_string(result.inliers.size()) + " inliers";
  return result;
}

Eigen::Isometry3d planeFrame(const Eigen::Vector4d& c, const Eigen::Vector3d& origin_hint,
                             const Eigen::Vector3d& x_hint) {
  const Eigen::Vector3d n = c.head<3>().normalized();
  const double d = c[3] / c.head<3>().norm();
  Eigen::Vector3d x = x_hint - x_hint.dot(n) * n;
  if (x.norm() < 1e-9) x = n.unitOrthogonal();
  x.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = n.cross(x);
  X.linear().col(2) = n;
  X.translation() = origin_hint - (n.dot(origin_hint) + d) * n;
  return X;
}

}  // namespace baseplan::perception
