// fit_cuboids: fits boxes standing on the dominant plane (floor or table) of one depth image and
// prints them as JSON on stdout (box centre, yaw and size in a frame on that plane, z up out of it,
// and the plane in the camera frame). Parsing and printing only; the work is
// perception::fitCuboidsOnDominantPlane. Exit codes: cli/cli.h (4: no box found).

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "baseplan/common/error.h"
#include "baseplan/perception/cuboid_fit.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/library_messages.h"
#include "cli/cli.h"

using namespace baseplan::perception;

int main(int argc, char** argv) {
  CLI::App app{
      "Fits boxes on the dominant plane of a depth image (16-bit PNG/TIFF mm, float TIFF m, .npy "
      "m).",
      "fit_cuboids"};
  std::string depth_path, intrinsics_path;
  CameraIntrinsics K;
  double scale = 0.001, plane_threshold = 0.02, region = 4.0;
  CuboidFitOptions opt;
  opt.floor_threshold = 0.01;
  opt.min_object_height = 0.02;
  opt.min_segment_pixels = 1500;
  app.add_option("--depth", depth_path, "depth image")->required();
  app.add_option("--intrinsics", intrinsics_path, "camera_info-style YAML (else --width ... --cy)");
  app.add_option("--width", K.width, "image width [px]")->check(CLI::Range(1, kMaxImageSide));
  app.add_option("--height", K.height, "image height [px]")->check(CLI::Range(1, kMaxImageSide));
  app.add_option("--fx", K.fx, "focal length x [px]")->check(baseplan::cli::kFinite);
  app.add_option("--fy", K.fy, "focal length y [px]")->check(baseplan::cli::kFinite);
  app.add_option("--cx", K.cx, "principal point x [px]")->check(baseplan::cli::kFinite);
  app.add_option("--cy", K.cy, "principal point y [px]")->check(baseplan::cli::kFinite);
  app.add_option("--scale", scale, "metres per unit of 16-bit images")
      ->capture_default_str()
      ->check(baseplan::cli::positiveAtMost(1.0, " m"));
  app.add_option("--plane-threshold", plane_threshold, "dominant plane RANSAC threshold [m]")
      ->capture_default_str()
      ->check(baseplan::cli::positiveAtMost(1.0, " m"));
  app.add_option("--region", region, "side of the square region on the plane that is searched [m]")
      ->capture_default_str()
      ->check(baseplan::cli::positiveAtMost(100.0, " m"));
  app.add_option("--floor-threshold", opt.floor_threshold, "floor refit threshold [m]")
      ->capture_default_str()
      ->check(baseplan::cli::positiveAtMost(1.0, " m"));
  app.add_option("--min-height", opt.min_object_height, "object points above the plane [m]")
      ->capture_default_str()
      ->check(baseplan::cli::positiveAtMost(10.0, " m"));
  app.add_option("--min-pixels", opt.min_segment_pixels, "smallest top face [px]")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  bool quiet = false;
  baseplan::cli::addQuietFlag(app, quiet);
  baseplan::cli::setExample(app,
                            "fit_cuboids --depth data/sessions/demo_regular/tray1/depth_0.png "
                            "--intrinsics data/sessions/demo_regular/camera.yaml --min-pixels 300 --region 1.0");
  return baseplan::cli::run(app, argc, argv, [&] {
    silenceLibraryMessages();  // PCL's own messages: our results report the same
    if (!intrinsics_path.empty()) K = loadCameraIntrinsics(intrinsics_path);
    if (auto e = K.validate(); !e.empty()) throw baseplan::InputError("intrinsics: " + e);
    DepthLoadOptions lopt;
    lopt.scale = scale;
    const cv::Mat depth = loadDepth(depth_path, K, lopt);
    Eigen::Isometry3d X_PlaneCamera;
    const CuboidFitResult r =
        fitCuboidsOnDominantPlane(depth, K, {region, region}, plane_threshold, opt, &X_PlaneCamera);
    const Eigen::Isometry3d X_CameraPlane = X_PlaneCamera.inverse();
    const Eigen::Vector3d n = X_CameraPlane.linear().col(2);
    nlohmann::json out;
    out["status"] = toString(r.status);
    out["message"] = r.message;
    out["plane_camera"] = {n.x(), n.y(), n.z(), -n.dot(X_CameraPlane.translation())};
    out["boxes"] = nlohmann::json::array();
    for (const auto& c : r.cuboids) {
      const Eigen::Vector3d p = c.X_TrayBox.translation();
      const Eigen::Vector3d p_C = X_CameraPlane * p;
      const Eigen::Vector2d uv = K.project(p_C);
      out["boxes"].push_back(
          {{"centre_plane", {p.x(), p.y(), p.z()}},
           {"yaw", std::atan2(c.X_TrayBox.linear()(1, 0), c.X_TrayBox.linear()(0, 0))},
           {"size", {c.size.x(), c.size.y(), c.size.z()}},
           {"centre_camera", {p_C.x(), p_C.y(), p_C.z()}},
           {"centre_pixel", {uv.x(), uv.y()}},
           {"points", c.point_count},
           {"rms_residual", c.rms_residual}});
    }
    std::cout << out.dump(2) << "\n";
    if (r.status == CuboidFitStatus::kOk) return baseplan::cli::kOk;
    std::cerr << "fit_cuboids: no box: " << r.message << "\n";  // said even with --quiet
    return baseplan::cli::kNoPlan;
  });
}
