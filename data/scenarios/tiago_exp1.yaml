# paper_exp1's layout (data/scenarios/paper_exp1.yaml: four trays on a 0.55 m bench, parts in trays 1, 2
# and 4) planned for a second robot, TIAGo, to show the pipeline end to end on a robot whose
# description no one here wrote. TIAGo's URDF is not in the repository: data/robots/tiago/robot.yaml
# names it as package://example-robot-data/..., found through $BASEPLAN_PACKAGE_PATH (see that file;
# test/apps/test_tiago.py sets it from the installed example-robot-data wheel).
name: tiago_exp1
robot:
  description: ../robots/tiago/robot.yaml
  # TIAGo's torso (0 to 0.35 m) at 0.3 m: the shoulder (arm_1_link) about 1.04 m above the floor.
  # The reachability database must be built for the same height (build_reachability_db --torso 0.3).
  torso_height: 0.3
# One top-down grasp per object, both hand orientations, as paper_exp1. The hey5 hand is held in a
# pre-grasp shape (data/robots/tiago/robot.yaml) whose curled fingers end about 0.02-0.04 m below
# its grasping frame, so the grasping frame sits at the part's top face (depth 0.001 m, the least
# the loader takes): deeper, the curled fingers meet the tray's floor. max_opening and clearance
# decide which faces a grasp may close across; the hand has no opening joint to set.
grasps: {max_opening: 0.1, clearance: 0.01, depth: 0.001, top_down: true, yaw_count: 2, side: false,
         max_grasps: 2}
# Trays: 0.4 x 0.3 x 0.1 m (the paper), walls and floor 0.01 m (own choice), on a workbench.
# Tray frame: origin at the centre of the floor's top surface, x along the 0.4 m side. Each tray has yaw
# -pi/2, so its x runs along Map -y and the robot (default approach: facing the tray's +y) works with
# base yaw 0, looking along Map +x at the trays' long side.
# Workbench and parts as paper_exp1 (bench top 0.55 m high, front edge at Map x = 0.45, tray centres
# at x = 0.62; parts 0.04 x 0.06 x 0.05 m, 0.08 m apart along the tray's x). Not moved: TIAGo reaches
# them with the torso at 0.3 m. Own change: each tray holds only paper_exp1's middle row (o5-o8): in the
# outer rows a part's face is 0.02 m from the tray's wall, too close for the curled hand (the tool
# finds no grasp of o1 there), and four parts per tray keep the ctest test fast.
tables:
  - {id: bench, pose: [0.75, 0.25, 0.55], size: [0.6, 3.5], leg: 0.05}
trays:
  - id: tray1
    pose: [0.62, -1.00, 0.56, 0, 0, -1.5707963267948966]
    objects:
      - {id: o5, pose: [-0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o6, pose: [-0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o7, pose: [0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o8, pose: [0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
  - id: tray2
    pose: [0.62, -0.50, 0.56, 0, 0, -1.5707963267948966]
    objects:
      - {id: o5, pose: [-0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o6, pose: [-0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o7, pose: [0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o8, pose: [0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
  - id: tray3
    pose: [0.62, 0.50, 0.56, 0, 0, -1.5707963267948966]
    objects:
      - {id: o5, pose: [-0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o6, pose: [-0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o7, pose: [0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o8, pose: [0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
  - id: tray4
    pose: [0.62, 1.50, 0.56, 0, 0, -1.5707963267948966]
    objects:
      - {id: o5, pose: [-0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o6, pose: [-0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o7, pose: [0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o8, pose: [0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
start: [-0.8, -2.0, 0.0]
goal: [-0.8, 2.5, 0.0]
target_trays: [tray1, tray2, tray4]
sigma: 0.1   # the paper: 10 cm average base positioning error
