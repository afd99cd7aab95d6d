#pragma once
// Perception for a recorded session (the paper, section VII): turns each tray's recordings into
// what the planner needs, and returns the scenario as perceived.
//
//  - every tray with a recording is localised from its AprilTag images (TrayLocalizer): X_MapTray;
//    a recording that states the tray's pose instead (io::TrayRecording::pose_stated) takes it;
//  - regular trays: cuboids fitted to each depth frame (fitCuboids, in the perceived tray frame)
//    become the tray's box objects, with the model-based cuboid grasps (scene::modelBasedGrasps);
//  - random bins: Domae's graspability on every depth frame inside the projected bin interior
//    (options.graspability, its levels and level_step overridden where the session states them),
//    the
//    captures united in the tray frame (G = G_1 ∪ … ∪ G_n) and grouped into non-solid targets
//    (scene::randomBinTargets).
// Trays without a recording keep their nominal pose and objects.
//
// "Could not perceive" (no tag found, no box fitted, no grasp) is a status with a message naming
// the tray and the image, not an exception; unreadable or mismatched files throw InputError.

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "baseplan/grasp/grasp_set.h"
#include "baseplan/io/session.h"
#include "baseplan/perception/cuboid_fit.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tray_localizer.h"
#include "baseplan/scene/random_bin_targets.h"
#include "baseplan/scene/scene.h"

namespace baseplan::session {

struct SessionPerceptionOptions {
  perception::TagDetectorOptions tags;
  perception::TrayLocalizerOptions localizer;
  perception::CuboidFitOptions cuboids;
  perception::GraspabilityOptions graspability;
  perception::GraspUnionOptions grasp_union;
  scene::RandomBinTargetOptions targets;
  /// Two frames' boxes closer than this (centre distance) are the same box [m].
  double box_merge_distance = 0.02;
  /// Random bins: a grasp is kept only when its centre (X_TrayGrasp's origin, perceived tray frame:
  /// z = 0 on the inner floor) lies inside the bin: within its inner walls in x and y, and from
  /// its floor up to `pile_above_rim` above its rim in z, each with `bin_slack` to spare. Depth
  /// from outside the bin (sensor noise, something between camera and bin, the bin's
  /// surroundings) then gives no target. A session may state pile_above_rim
  /// (io::SessionGraspability).
  double pile_above_rim = 0.1;  ///< parts may heap this far above the rim [m], in [0, 1]
  double bin_slack = 0.02;      ///< depth noise and tray pose error allowed [m], in [0, 0.2]
  /// Skip perception: use the scenario's tray poses and objects as ground truth.
  bool ground_truth = false;
  /// Keep overlay images (detected tags, fitted boxes, graspability) in the result.
  bool overlays = true;
  /// Trays perceived at once, each on its own thread with its own tag detector (0: all hardware
  /// threads; 1: one after the other). The result does not depend on it.
  int threads = 0;
  std::string validate() const;
};

/// What a random bin's grasp overlay of one capture is drawn from (kept to mark, after planning,
/// the grasps of dropped groups: markDroppedGrasps).
struct GraspCaptureView {
  size_t overlay = 0;  ///< index into TrayPerception::overlays
  cv::Mat depth;       ///< CV_32FC1 [m]
  perception::GraspabilityResult result;  ///< its grasps (no maps)
  cv::Mat roi;                            ///< the bin interior searched
  perception::HandModel hand;
  /// Per grasp of `result`, the id of the group its own position falls in
  /// (scene::randomBinGroupId; a grasp merged into another capture's copy may be grouped by that
  /// copy's position, a few millimetres away).
  std::vector<std::string> group_ids;
};

struct TrayPerception {
  std::string tray_id;
  io::Placement placement = io::Placement::kRegular;
  bool ok = false;
  std::string message;  ///< what was found, or why the tray could not be perceived
  Eigen::Isometry3d X_MapTray = Eigen::Isometry3d::Identity();  ///< perceived (or stated)
  /// The pose is the session's stated one (no tag images), not localised.
  bool pose_stated = false;
  double correction_m = 0.0;    ///< distance between the perceived and the nominal tray origin [m]
  double correction_rad = 0.0;  ///< rotation between the perceived and the nominal tray [rad]
  int tags_detected = 0;
  int tags_refined_on_image = 0;      ///< of those, poses refined on the image (tag_image_refine.h)
  std::vector<perception::FittedCuboid> cuboids;  ///< regular: boxes in the perceived tray frame
  std::vector<int>
      grasps_per_capture;  ///< random: grasps found in each depth frame (inside the bin)
  /// random: per depth frame, grasps dropped because their centre lies outside the bin
  /// (SessionPerceptionOptions::pile_above_rim)
  std::vector<int> grasps_outside_bin;
  int united_grasps = 0;                ///< random: |G_1 ∪ … ∪ G_n|
  int targets = 0;                      ///< objects (regular) or grasp groups (random)
  std::vector<std::pair<std::string, cv::Mat>> overlays;  ///< (file name, BGR image)
  std::vector<GraspCaptureView> grasp_views;              ///< random, with overlays: per capture
};

/// Redraws a random bin's grasp overlays with the grasps of the groups `dropped_ids` (object ids
/// "<tray>/g<ix>_<iy>") marked as dropped (session/session_overlays.h drawGraspOverlay).
void markDroppedGrasps(TrayPerception& tray, const std::vector<std::string>& dropped_ids);

struct SessionPerception {
  enum class Status { kOk, kFailed };
  Status status = Status::kOk;
  std::string message;
  scene::Scenario scenario;             ///< as perceived
  std::vector<grasp::GraspSet> grasps;  ///< per global object index of `scenario`
  std::vector<TrayPerception> trays;    ///< one per recording, in session order
  double seconds = 0.0;
};

const char* toString(SessionPerception::Status status);

/// Runs perception on every recording of the session. Throws InputError on unreadable files, a
/// frame whose size does not match its intrinsics, or invalid options.
SessionPerception perceiveSession(const io::Session& session,
                                  const SessionPerceptionOptions& options = {});

}  // namespace baseplan::session
