// graspability_overlay: runs fast graspability evaluation on a depth image and writes a PNG
// overlay.
//
//   graspability_overlay --depth d.npy --intrinsics camera_info.yaml [--tf phoxi_to_world.tf] --out o.png
//   graspability_overlay --depth d.npy --intr phoxi.intr ...   (autolab_core .intr JSON instead)
//
// With --tf (autolab_core RigidTransform text: from, to, translation, 3 rotation rows; camera to a
// z-up world) the bin interior is found from heights and used as the ROI. Prints one JSON summary.
// Exit codes: cli/cli.h (4: no bin interior found).
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>

#include "baseplan/common/error.h"
#include "baseplan/perception/image_file.h"
#include "baseplan/common/atomic_file.h"
#include "baseplan/perception/autolab_calib.h"
#include "baseplan/perception/bin_interior.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/graspability_overlay.h"
#include "cli/cli.h"

using namespace baseplan;
using namespace baseplan::perception;

int main(int argc, char** argv) {
  CLI::App app{"Fast graspability evaluation on one depth image, with a PNG overlay",
               "graspability_overlay"};
  std::string depth_path, intr_path, intrinsics_path, tf_path, out_path;
  bool quiet = false;
  GraspabilityOptions options;
  BinInteriorOptions bin;
  app.add_option("--depth", depth_path, "depth image (.npy float32 m, PNG/TIFF)")->required();
  auto* yaml_option = app.add_option("--intrinsics", intrinsics_path,
                                     "camera intrinsics, camera_info YAML (as everywhere else)");
  app.add_option("--intr", intr_path, "camera intrinsics, autolab_core .intr JSON instead")
      ->excludes(yaml_option);
  app.add_option("--tf", tf_path, "camera-to-world transform (autolab_core .tf)");
  bool force = false;
  app.add_option("--out", out_path, "overlay PNG: new, or an overlay this tool wrote (replaced)")
      ->required();
  cli::addForceFlag(app, force);
  const auto metres = cli::positiveAtMost(1.0, " m");
  app.add_option("--opening", options.hand.opening_width, "opening width [m]")->check(metres);
  app.add_option("--finger-width", options.hand.finger_width, "[m]")->check(metres);
  app.add_option("--finger-thickness", options.hand.finger_thickness, "[m]")->check(metres);
  app.add_option("--insertion", options.hand.insertion_depth, "[m]")->check(metres);
  app.add_option("--rotations", options.num_rotations)->check(CLI::Range(1, 360));
  app.add_option("--levels", options.num_levels)->check(CLI::Range(1, 100));
  app.add_option("--level-step", options.level_step, "[m]")->check(metres);
  app.add_option("--max-grasps", options.max_grasps)->check(CLI::Range(0, 1000000));
  app.add_option("--margin", bin.margin, "bin interior margin [m]")
      ->check(cli::finiteIn(0.0, 1.0, " m"));
  std::string debug_dir;
  int scale = 1;
  app.add_option("--scale", scale, "enlarge the overlay by this factor (nearest)")
      ->check(CLI::Range(1, 16));
  app.add_option("--debug-dir", debug_dir,
                 "also write height.png, rim.png, bin.png here (new, empty or a previous debug "
                 "folder of this tool)");
  cli::addQuietFlag(app, quiet);  // nothing goes to stderr but errors and the bin warning
  cli::setExample(app,
                  "graspability_overlay --depth data/sessions/demo_random/bin1/depth_0.png "
                  "--intrinsics data/sessions/demo_random/camera.yaml --out /tmp/grasps.png");
  return cli::run(app, argc, argv, [&] {
    if (intrinsics_path.empty() == intr_path.empty())
      throw cli::UsageError("give the camera intrinsics with --intrinsics (camera_info YAML) or "
                            "--intr (autolab .intr JSON)");
    OutputOptions output;  // checked before any work
    output.force = force;
    output.inputs = {depth_path, intr_path.empty() ? intrinsics_path : intr_path, tf_path};
    output.tool = "graspability_overlay";
    checkOutputFile(out_path, output,
                    [](const std::string& p) { return isMarkedPng(p, "baseplan graspability_overlay"); });
    if (!debug_dir.empty()) checkOutputFolder(debug_dir, output);
    const CameraIntrinsics K = intr_path.empty() ? loadCameraIntrinsics(intrinsics_path)
                                                 : loadAutolabIntrinsics(intr_path);
    const cv::Mat depth = loadDepth(depth_path, K);
    nlohmann::json j;
    cv::Mat bin_mask;
    if (!tf_path.empty()) {
      const BinInterior b = findBinInterior(depth, K, loadAutolabTransform(tf_path), bin);
      j["bin"] = {{"status", b.message},
                  {"area_px", b.area},
                  {"rim_height", b.rim_height},
                  {"floor_height", b.floor_height}};
      if (!debug_dir.empty()) {
        StagedFolder staged(debug_dir, output);
        cv::Mat h8;
        b.height.convertTo(h8, CV_8U, 255.0 / 0.2, 0.02 * 255.0 / 0.2);
        const std::pair<const char*, const cv::Mat*> images[] = {
            {"height.png", &h8}, {"rim.png", &b.rim}, {"bin.png", &b.mask}};
        for (const auto& [name, image] : images)
          writeFileAtomic((staged.path() / name).string(),
                          encodeMarkedPng(*image, "baseplan graspability_overlay"));
        staged.commit();
      }
      if (b.status != BinInterior::Status::Ok) {
        std::cerr << "graspability_overlay: bin interior: " << b.message << "\n";
        return cli::kNoPlan;
      }
      options.roi_mask = b.objects;
      bin_mask = b.mask;
    }
    const GraspabilityResult r = evaluateGraspability(depth, K, options);
    j["grasps"] = r.grasps.size();
    j["z_top"] = r.z_top;
    j["px_per_m"] = r.px_per_m;
    j["message"] = r.message;
    cv::Mat overlay = drawGraspabilityOverlay(depth, r, options.hand, bin_mask);
    if (scale > 1) cv::resize(overlay, overlay, {}, scale, scale, cv::INTER_NEAREST);
    checkOutputFile(out_path, output,
                    [](const std::string& p) { return isMarkedPng(p, "baseplan graspability_overlay"); });
    writeFileAtomic(out_path, encodeMarkedPng(overlay, "baseplan graspability_overlay"));
    std::cout << j.dump() << "\n";
    return cli::kOk;
  });
}
