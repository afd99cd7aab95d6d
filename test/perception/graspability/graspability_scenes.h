#pragma once
// Synthetic top-down scenes for the graspability tests: a tray seen by a camera 0.7 m above its
// floor, rendered with perception/depth_renderer.h.

#include <opencv2/imgproc.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/depth_renderer.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/render_scene.h"
#include "test_utils/test_camera.h"

namespace baseplan::perception::test {

/// Tray frame = World. Camera 0.7 m above the floor centre looking down (image up = tray +x).
struct TrayScene {
  CameraIntrinsics K = baseplan::test::vgaCamera();
  TrayGeometry tray;
  RenderScene scene;
  Eigen::Isometry3d X_WorldCamera = lookAt({0, 0, 0.7}, {0, 0, 0}, Eigen::Vector3d::UnitX());

  TrayScene() { addTray(scene, Eigen::Isometry3d::Identity(), tray); }

  /// A box standing on the floor, centred at (x, y), yaw about z.
  void addBox(double x, double y, double yaw, const Eigen::Vector3d& size, int id) {
    RenderBox b;
    b.X_WorldBox =
        Eigen::Translation3d(x, y, size.z() / 2) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    b.size = size;
    b.id = id;
    scene.boxes.push_back(b);
  }

  DepthRender render() const { return renderDepth(scene, K, X_WorldCamera); }

  /// ROI: the projection of the tray's inner floor rectangle.
  cv::Mat innerFloorMask() const {
    const Eigen::Vector2d in = tray.innerSize() / 2;
    std::vector<cv::Point> poly;
    for (const auto& c : {Eigen::Vector2d(-in.x(), -in.y()), Eigen::Vector2d(in.x(), -in.y()),
                          Eigen::Vector2d(in.x(), in.y()), Eigen::Vector2d(-in.x(), in.y())}) {
      const Eigen::Vector2d uv =
          K.project(X_WorldCamera.inverse() * Eigen::Vector3d(c.x(), c.y(), 0));
      poly.emplace_back(static_cast<int>(std::lround(uv.x())),
                        static_cast<int>(std::lround(uv.y())));
    }
    cv::Mat m = cv::Mat::zeros(K.height, K.width, CV_8UC1);
    cv::fillConvexPoly(m, poly, cv::Scalar(255));
    return m;
  }

  /// World point seen at pixel (u, v) of a render (NaN depth: NaN point).
  Eigen::Vector3d worldPoint(const DepthRender& r, int u, int v) const {
    const float z = r.true_depth.at<float>(v, u);
    return X_WorldCamera * K.backProject(u, v, z);
  }
};

}  // namespace baseplan::perception::test
