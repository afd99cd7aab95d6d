#pragma once
// Synthetic session recording: renders, for every tray of a scenario, the images plan_session
// works from (io/session.h) and writes a complete session folder.
//
// Per tray (Map frame, units m, rad):
//  - two head-camera poses where Fetch's head camera would be when the robot stands at the tray,
//    each at a height above the floor and a horizontal distance in front of the tray centre
//    (against the robot's facing direction Tray::baseYaw()), looking at the tray centre: the tag
//    camera (torso down, on approach: `tag_camera_height`, `tag_camera_distance`) and the depth
//    camera of regular trays (close, torso lifted: `head_camera_height`, `head_camera_distance`,
//    high enough to see over the front wall onto the boxes nearest to it);
//  - a tag image (8-bit PNG) from the tag camera showing the tray's tag36h11 tag. The tag is on
//    the outside of the tray's front wall (the wall facing the robot). When the scenario gives the
//    tray no tag, one is chosen: id = 1 + the tray's index, edge `default_tag_size`, centred on the
//    front wall's outer face, its z out of the wall, its y up; it is written into the session's
//    scenario copy;
//  - depth frames (16-bit PNG, mm) with `depth_noise` Gaussian noise of the whole scene (tables,
//    shelves, obstacles, all trays, their objects or piles):
//      regular trays: one frame from the head (depth) camera, the scenario's box objects in the
//      trays; random trays: `captures` frames from an overhead camera (PhoXi-like)
//      `overhead_height`
//        above the tray floor looking straight down, each capture a new seeded random pile
//        (render_scene.h addRandomPile) in every random tray.
// Output folder: session.yaml, scenario.yaml (a copy of the scenario: robot/octomap paths made
// relative to the session folder, tags added, the random trays' objects and targets removed: their
// ground truth is the piles in ground_truth.json), camera.yaml (the intrinsics), ground_truth.json
// (true tray poses, tag offsets, camera poses, boxes of regular trays in Map and Tray frames, the
// pile of every random capture in the Tray frame) and <tray>/tags.png, <tray>/depth_<k>.png.
// The folder is written to a temporary sibling and renamed into place: it appears complete or not
// at all. Output is deterministic for fixed options (seeded noise and piles).

#include <cstdint>
#include <string>
#include <vector>

#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/render_scene.h"
#include "baseplan/scene/scene.h"

namespace baseplan::perception {

struct SessionRecorderOptions {
  std::vector<std::string> random_trays;  ///< tray ids recorded as random bins; others: regular
  int captures = 4;                       ///< depth captures per random bin (each a new pile)
  std::uint64_t seed = 1;                 ///< seeds piles, depth noise and tag image noise
  /// A Primesense-like (Carmine / Fetch head) camera: 640 x 480, fx = fy = 525 px.
  CameraIntrinsics intrinsics{640, 480, 525.0, 525.0, 319.5, 239.5};
  double tag_camera_height = 1.05;    ///< above the floor [m] (Fetch, torso down)
  double tag_camera_distance = 0.7;   ///< horizontally in front of the tray centre [m]
  double head_camera_height = 1.45;   ///< above the floor [m] (Fetch, torso lifted)
  double head_camera_distance = 0.5;  ///< horizontally in front of the tray centre [m]
  double overhead_height = 0.8;       ///< overhead camera above the tray floor [m]
  double depth_noise = 0.001;         ///< Gaussian depth noise sigma [m]
  double default_tag_size = 0.08;     ///< black-square edge of a tag the recorder adds [m]
  PileOptions pile;                   ///< random piles (seed and first_id are set per capture)
  std::string name;                   ///< session name; "" = the output folder's name
  bool overwrite = false;             ///< replace an existing output folder
  std::string validate() const;
};

struct SessionRecordResult {
  std::string folder;  ///< absolute path of the written session folder
  int trays = 0;
  int tag_images = 0;
  int depth_frames = 0;
  int pile_parts = 0;        ///< parts over all random captures
  std::uintmax_t bytes = 0;  ///< total size of the folder's files
};

/// Records `scenario` (loaded with scene::loadScenario: its `source` YAML is copied) into the
/// folder `out_dir`. Throws InputError on invalid options, an unknown random tray id, a scenario
/// without source file, an existing `out_dir` without `overwrite`, or a file that cannot be
/// written (nothing is left behind then).
SessionRecordResult recordSession(const scene::Scenario& scenario, const std::string& out_dir,
                                  const SessionRecorderOptions& options = {});

}  // namespace baseplan::perception
