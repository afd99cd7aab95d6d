#pragma once
// A recorded session: the plain data plan_session works from. Loaded from <folder>/session.yaml.
//
// Format (paths relative to the session folder; lengths m, angles rad; poses [x, y, z, roll, pitch,
// yaw] with R = Rz(yaw) Ry(pitch) Rx(roll)):
//
//   name: demo_regular                 # optional, default: the folder name
//   allow_absolute_paths: false        # optional: true lets scenario, image and intrinsics paths
//                                      #   be absolute or lead out of the session folder; by
//                                      #   default they must lie inside it (links resolved)
//   scenario: scenario.yaml            # required: the scene (scene::loadScenario format): nominal
//                                      #   tray poses with their tags, tables, obstacles, octomap,
//                                      #   start, goal, target_trays, sigma. Objects listed in a
//                                      #   *regular* tray are ground truth, used only
//                                      #   by --ground-truth.
//   database:                          # optional
//     path: fetch.bpdb                 # default: $BASEPLAN_CACHE_DIR (or ~/.cache/baseplan)/
//                                      #   fetch_<hash of the parameters and robot>.bpdb
//     joint_step: 0.35                 # build parameters used when the file is missing; a
//     xyz_resolution: 0.1              #   parameter stated here must also match an existing
//     rpy_resolution: 0.26             #   file (checked when it is loaded)
//   task:                              # optional
//     scheme: all                      # all | updateR | updateT
//     update_stops: fewest             # updateR/updateT: fewest | static (plan/update_schemes.h)
//     objects_per_round: 1             # objects picked per tray per round; only 1 is supported
//     sigma: 0.1                       # overrides the scenario's sigma (Session::scenario.sigma)
//     rule: probability                # and the plan-choice keys of scene/planning_task.h (rule,
//     p_min: 0.95                      #   p_min, plan_p_min, placement, objective, base_speed,
//                                      #   stop_overhead, recovery_time), each overriding the
//                                      #   scenario's task (Session::scenario.task)
//   graspability:                      # optional: random bins' grasp search (perception/
//     levels: 10                       #   graspability.h num_levels, default 5: cut planes from
//     level_step: 0.01                 #   the heap's top down, level_step [m] apart; a deep real
//                                      #   heap needs more than the default 5 cm)
//     pile_above_rim: 0.1              #   grasps are kept only inside the bin: between its floor
//                                      #   and this height [m] above its rim (default 0.1; see
//                                      #   SessionPerceptionOptions::pile_above_rim)
//   recordings:                        # required: one entry per tray to perceive
//     - tray: tray1                    # a tray id of the scenario
//       placement: regular             # regular (cuboid fitting) | random (graspability)
//       tag_images:                    # at least one; used to localise the tray
//         - {image: tray1/tags.png, intrinsics: camera.yaml, camera_pose: [...]}   # X_MapCamera
//       depth_frames:                  # at least one
//         - {image: tray1/depth_0.png, intrinsics: camera.yaml, camera_pose: [...], scale: 0.001}
//     - tray: bin1                     # a tray without tag images (e.g. real captures with no
//       placement: random              #   tag in view): its pose X_MapTray stated instead,
//       pose: [0.62, 0, 0.56, 0, 0, -1.5707963]   # [x, y, z, roll, pitch, yaw]; exactly one of
//       depth_frames:                  #   tag_images and pose per recording
//         - {image: bin1/capture.npy, intrinsics: phoxi.yaml, camera_pose: [...]}
//
// camera_pose is the camera's optical frame (x right, y down, z forward) in the Map frame.
// intrinsics: a camera_info-style YAML (perception/camera_intrinsics.h loadCameraIntrinsics: width/
// height or image_width/image_height, and K, camera_matrix or fx, fy, cx, cy). Depth images: 16-bit
// PNG/TIFF in units of `scale` metres (0 = no data), float TIFF or .npy in metres, or an organised
// .pcd point cloud whose z is the depth in metres (depth_io.h, pcd_depth.h; `scale` is not used
// for float formats).
// Each tray id appears in at most one recording. Sessions are written by record_session
// (perception/session_recorder.h); data/sessions/ holds two.
// Every error is an InputError "<file>: <field>: expected <...>, got <...>"; every referenced file
// must exist and be a regular file (checked at load). The YAML is parsed strictly (a duplicate key,
// a second document or a non-scalar key is refused with its line).

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "baseplan/scene/scene.h"

namespace baseplan::io {

enum class Placement { kRegular, kRandom };
const char* toString(Placement placement);

/// One recorded image with its camera.
struct CameraFrame {
  std::string image;       ///< absolute path (PNG/TIFF/.npy)
  std::string intrinsics;  ///< absolute path of the camera_info-style YAML
  Eigen::Isometry3d X_MapCamera = Eigen::Isometry3d::Identity();
  double depth_scale = 0.001;  ///< metres per unit of a 16-bit depth image
};

struct TrayRecording {
  std::string tray_id;
  Placement placement = Placement::kRegular;
  std::vector<CameraFrame> tag_images;  ///< empty exactly when pose_stated
  std::vector<CameraFrame> depth_frames;
  /// The session states the tray's pose (`pose:`) instead of tag images: perception takes
  /// X_MapTray as it is (no localisation).
  bool pose_stated = false;
  Eigen::Isometry3d X_MapTray = Eigen::Isometry3d::Identity();  ///< when pose_stated
};

struct DatabaseSettings {
  std::string path;  ///< absolute path (resolved default when the YAML gives none)
  double joint_step = 0.35;
  double xyz_resolution = 0.1;
  double rpy_resolution = 0.26;
  /// Which of the three the session states (they must then match an existing database file).
  bool joint_step_stated = false, xyz_resolution_stated = false, rpy_resolution_stated = false;
  bool path_stated = false;  ///< `path` was given (else it is the cache's default file)
};

struct SessionTask {
  std::string scheme = "all";           ///< all | updateR | updateT
  std::string update_stops = "fewest";  ///< fewest | static (plan::UpdateStops)
  int objects_per_round = 1;  ///< 1 (the update schemes pick one object per tray per round)
};

/// Graspability settings the session states (0: not stated, the perception options' value).
struct SessionGraspability {
  int levels = 0;           ///< depth levels (GraspabilityOptions::num_levels), in [1, 100]
  double level_step = 0.0;  ///< [m] between cut planes, in (0, 0.2]
  double pile_above_rim = -1.0;  ///< [m] in [0, 1]; negative: not stated
};

struct Session {
  std::string name;
  std::string folder;  ///< absolute path of the session folder
  std::string source;  ///< absolute path of session.yaml
  scene::Scenario scenario;
  DatabaseSettings database;
  SessionTask task;
  SessionGraspability graspability;
  std::vector<TrayRecording> recordings;

  /// The recording of a tray, nullptr when none.
  const TrayRecording* recording(const std::string& tray_id) const;
};

/// Loads <folder>/session.yaml (or the YAML file itself when `path` is a file). Throws InputError.
Session loadSession(const std::string& path);

/// Same from YAML text: `folder` is the session folder (relative paths resolve against it, and are
/// confined to it), `source` names the text in errors.
Session loadSessionFromString(const std::string& yaml, const std::string& folder,
                              const std::string& source);

/// Every file and folder the session reads (the session folder, its YAML, the scenario and the
/// files the scenario names, images, intrinsics, the database file): the paths an output must
/// never replace (common/atomic_file.h OutputOptions::inputs).
std::vector<std::string> sessionInputs(const Session& session);

/// The default database file for these build parameters and robot:
/// $BASEPLAN_CACHE_DIR or $XDG_CACHE_HOME/baseplan or ~/.cache/baseplan, then
/// "<robot>_<16 hex digits of a hash of the parameters and the robot's hash>.bpdb", <robot> being
/// `robot_name` (the URDF's robot name, e.g. "fetch") lower-cased, with every character other than
/// a-z, 0-9, '-' and '_' replaced by '_', at most 40 characters, "robot" when empty.
std::string defaultDatabasePath(const DatabaseSettings& settings, const std::string& robot_name,
                                std::uint64_t robot_hash);

}  // namespace baseplan::io
