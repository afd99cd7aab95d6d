#pragma once
// Loads a Scenario (scene.h) from a YAML file. Format (all lengths m, angles rad; poses are
// [x, y, z, roll, pitch, yaw] with R = Rz(yaw) Ry(pitch) Rx(roll), or [x, y, z] for no rotation;
// planar poses are [x, y, yaw]):
//
//   name: paper_row9                     # optional, default: the file name
//   robot:                               # required
//     urdf: ../robots/fetch/fetch.urdf   # relative paths are resolved against the YAML's folder
//     allowed_collisions: ../robots/fetch/allowed_collisions.yaml   # optional
//     torso_height: 0.0                  # optional: the robot's torso_joint value (Fetch: 0)
//     # optional, defaults from the robot's description (robot.yaml beside the URDF, or
//     # description: F): root_link, tip_link, arm_joints, held_joints, joint_values,
//     # torso_joint, base_height, padding (scene/robot_description.h)
//   grasps: {max_opening: 0.1, clearance: 0.01, depth: 0.02, top_down: true, yaw_count: 1,
//            side: false, max_grasps: 1}  # optional, CuboidGraspOptions
//   tables:    [{id, pose, size: [l, w], thickness: 0.03, leg: 0.05}]   # pose: top surface centre
//   shelves:   [{id, pose, size: [d, w, h], thickness: 0.02, boards: [h1, ...]}]
//   boxes:     [{id, pose, size: [x, y, z]}]
//   cylinders: [{id, pose, radius, length}]
//   octomap: env.bt                      # optional; must be a readable OctoMap binary file
//   trays:                               # required, at least one
//     - id: tray1
//       pose: [...]                      # X_MapTray
//       size: [0.4, 0.3, 0.1]            # optional, default
//       wall_thickness: 0.01             # optional
//       floor_thickness: 0.01            # optional
//       approach_yaw: 0.0                # optional (see scene.h)
//       tag: {id: 3, pose: [...], size: 0.08}   # optional; pose: X_TagTray; size: black square [m]
//       objects: [{id, pose, size}]      # pose: X_TrayObject; or, for identical objects in a grid,
//         - grid: {rows: 3, columns: 4, pitch: [0.08, 0.09], first: [-0.12, -0.09, 0.025],
//                  size: [0.04, 0.06, 0.05], id_prefix: o, first_number: 1}
//                                        # pitch: [columns along Tray x, rows along Tray y] [m];
//                                        # first: X_TrayObject of row 0, column 0; ids o1, o2, …
//                                        # row by row (object_grid.h); may be mixed with objects
//       targets: [o1, o2]                # optional, default all objects
//   start: [x, y, yaw]                   # optional
//   goal: [x, y, yaw]                    # optional
//   target_trays: [tray1, tray2]         # optional, default all trays; each listed once, and a
//                                        # plan visits at most 64 (plan::kMaxPlanTrays): a
//                                        # larger task is planned in parts
//   sigma: 0.1                           # optional
//   task: {rule: probability, p_min: 0.95}  # optional: how the plan is chosen (planning_task.h)
//
// Unknown keys are refused (they are usually typos). The YAML is parsed strictly: a key given
// twice, a second document, a key that is not a plain scalar are refused naming the line. Numbers
// must be finite; coordinates and lengths at most 1000 m, tray, object and tag sizes at most 10 m,
// lists at most 10000 items. Every error is an InputError "<file>: <field>: expected <...>, got
// <...>".

#include <string>
#include <vector>

#include "baseplan/scene/scene.h"

namespace baseplan::scene {

/// Reads and validates a scenario file. Throws InputError (missing or unreadable file, malformed
/// YAML, missing field, wrong type, non-positive size, unknown tray or object id, two trays whose
/// bodies interpenetrate by more than 1 mm (touching is fine; scene.h trayPenetration), unreadable
/// OctoMap...).
Scenario loadScenario(const std::string& path);

/// Same from YAML text; relative paths are resolved against `base_dir`; `source` names it in
/// errors.
Scenario loadScenarioFromString(const std::string& yaml, const std::string& base_dir,
                                const std::string& source = "<scenario>");

/// The files a scenario reads (its YAML, the URDF, the allowed-collision list, the OctoMap): the
/// paths an output must never replace (common/atomic_file.h OutputOptions::inputs).
std::vector<std::string> scenarioInputs(const Scenario& scenario);

}  // namespace baseplan::scene
