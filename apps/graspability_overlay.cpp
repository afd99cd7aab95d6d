// graspability_overlay: runs fast graspability evaluation on a depth image and writes a PNG
// overlay.
//
//   graspability_overlay --depth d.npy --intr phoxi.intr [--tf phoxi_to_world.tf] --out o.png
//
// With --tf (autolab_core RigidTransform text: from, to, translation, 3 rotation rows; camera to a
// z-up world) the bin interior is found from heights and used as the ROI. Prints one JSON summary.
// Exit codes: cli/cli.h (4: no bin interior found).
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>

#include "baseplan/common/error.h"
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
  std::string depth_path, intr_path, tf_path, out_path;
  GraspabilityOptions options;
  BinInteriorOptions bin;
  app.add_option("--depth", depth_path, "depth image (.npy float32 m, PNG/TIFF)")->required();
  app.add_option("--intr", intr_path, "intrinsics (autolab_core .intr JSON)")->required();
  app.add_option("--tf", tf_path, "camera-to-world transform (autolab_core .tf)");
  app.add_option("--out", out_path, "overlay PNG")->required();
  app.add_option("--opening", options.hand.opening_width, "opening width [m]");
  app.add_option("--finger-width", options.hand.finger_width, "[m]");
  app.add_option("--finger-thickness", options.hand.finger_thickness, "[m]");
  app.add_option("--insertion", options.hand.insertion_depth, "[m]");
  app.add_option("--rotations", options.num_rotations);
  app.add_option("--levels", options.num_levels);
  app.add_option("--level-step", options.level_step, "[m]");
  app.add_option("--max-grasps", options.max_grasps);
  app.add_option("--margin", bin.margin, "bin interior margin [m]");
  std::string debug_dir;
  int scale = 1;
  app.add_option("--scale", scale, "enlarge the overlay by this factor (nearest)");
  app.add_option("--debug-dir", debug_dir, "also write height.png, rim.png, bin.png here");
  return cli::run(app, argc, argv, [&] {
    const CameraIntrinsics K = loadAutolabIntrinsics(intr_path);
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
        cv::Mat h8;
        b.height.convertTo(h8, CV_8U, 255.0 / 0.2, 0.02 * 255.0 / 0.2);
        cv::imwrite(debug_dir + "/height.png", h8);
        cv::imwrite(debug_dir + "/rim.png", b.rim);
        cv::imwrite(debug_dir + "/bin.png", b.mask);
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
    if (!cv::imwrite(out_path, overlay))
      throw InputError::field(out_path, "file", "a writable PNG path", "write failed");
    std::cout << j.dump() << "\n";
    return cli::kOk;
  });
}
