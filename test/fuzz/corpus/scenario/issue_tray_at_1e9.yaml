# The paper's first experiment (section VII-A, "regularly placed, globally static base sequence"):
# four trays, the parts to collect lie in trays 1, 2 and 4; the robot starts at one end and ends at the
# other. Own layout (the paper shows a photo only): trays 1 and 2 are 0.5 m apart centre to centre (the
# paper's spacing, whose intersection is robust to sigma = 0.1 m), tray 3 is 1.0 m further and tray 4
# another 1.0 m, so that tray 4 needs its own stop. Every object is a target (the globally static scheme
# plans for all objects of a tray).
name: paper_exp1
robot:
  urdf: ../robots/fetch/fetch.urdf
  allowed_collisions: ../robots/fetch/allowed_collisions.yaml
  # Own choice: the torso raised to 0.38 m (Fetch's range 0 to 0.386 m) for work at a bench. With
  # exact IK (query_refined) and the torso down, one tray's region is only about 0.22 m deep (the base
  # meets the bench, the far row is out of reach behind it) and no two trays share a stop at sigma 0.1 m.
  # The reachability database must be built for the same height (build_reachability_db --torso 0.38).
  torso_height: 0.38
# One top-down grasp per object (the paper: "every object is provided with one candidate grasp"):
# fingers closing across the object's 0.04 m side (the tray's x), 0.01 m clearance each side,
# fingertips 0.02 m below the top face. Both hand orientations of that grasp (yaw_count 2: the hand
# turned by pi about the approach axis puts the symmetric fingers in the same places) are offered to
# the IK, as a planner for a parallel gripper should.
grasps: {max_opening: 0.1, clearance: 0.01, depth: 0.02, top_down: true, yaw_count: 2, side: false,
         max_grasps: 2}
# Trays: 0.4 x 0.3 x 0.1 m (the paper), walls and floor 0.01 m (own choice), on a workbench.
# Tray frame: origin at the centre of the floor's top surface, x along the 0.4 m side. Each tray has yaw
# -pi/2, so its x runs along Map -y and the robot (default approach: facing the tray's +y) works with
# base yaw 0, looking along Map +x at the trays' long side.
# Workbench: a top 0.03 m thick on 0.05 m legs at its corners, top surface 0.55 m high (own choice: the
# paper does not give it). Fetch's base (0.36 m tall) fits under the top, as under a factory workbench
# with kick space, so the base can reach closer than the bench edge. Front edge at Map x = 0.45; tray centres at x = 0.62.
# Objects: 12 boxes 0.04 x 0.06 x 0.05 m per tray in a 3 x 4 grid (own choice of size and pitch:
# columns 0.08 m apart along the tray's x, rows 0.09 m apart along y, so that the open fingers and the
# 0.126 m wide palm clear the neighbours and the walls).
tables:
  - {id: bench, pose: [0.75, 0.25, 0.55], size: [0.6, 3.5], leg: 0.05}
trays:
  - {id: far, pose: [1e9, 1e9, 0.5]}
  - id: tray1
    pose: [0.62, -1.00, 0.56, 0, 0, -1.5707963267948966]
    objects:
      - {id: o1, pose: [-0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o2, pose: [-0.04, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o3, pose: [0.04, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o4, pose: [0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o5, pose: [-0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o6, pose: [-0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o7, pose: [0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o8, pose: [0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o9, pose: [-0.12, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o10, pose: [-0.04, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o11, pose: [0.04, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o12, pose: [0.12, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
  - id: tray2
    pose: [0.62, -0.50, 0.56, 0, 0, -1.5707963267948966]
    objects:
      - {id: o1, pose: [-0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o2, pose: [-0.04, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o3, pose: [0.04, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o4, pose: [0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o5, pose: [-0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o6, pose: [-0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o7, pose: [0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o8, pose: [0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o9, pose: [-0.12, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o10, pose: [-0.04, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o11, pose: [0.04, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o12, pose: [0.12, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
  - id: tray3
    pose: [0.62, 0.50, 0.56, 0, 0, -1.5707963267948966]
    objects:
      - {id: o1, pose: [-0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o2, pose: [-0.04, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o3, pose: [0.04, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o4, pose: [0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o5, pose: [-0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o6, pose: [-0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o7, pose: [0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o8, pose: [0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o9, pose: [-0.12, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o10, pose: [-0.04, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o11, pose: [0.04, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o12, pose: [0.12, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
  - id: tray4
    pose: [0.62, 1.50, 0.56, 0, 0, -1.5707963267948966]
    objects:
      - {id: o1, pose: [-0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o2, pose: [-0.04, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o3, pose: [0.04, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o4, pose: [0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o5, pose: [-0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o6, pose: [-0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o7, pose: [0.04, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o8, pose: [0.12, 0.00, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o9, pose: [-0.12, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o10, pose: [-0.04, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o11, pose: [0.04, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
      - {id: o12, pose: [0.12, 0.09, 0.025], size: [0.04, 0.06, 0.05]}
start: [-0.8, -2.0, 0.0]
goal: [-0.8, 2.5, 0.0]
target_trays: [tray1, tray2, tray4]
sigma: 0.1   # the paper: 10 cm average base positioning error
