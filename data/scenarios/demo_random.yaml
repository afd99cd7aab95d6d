# Randomly placed parts in bins (the paper's section VII-B setting, "Rand/ALL"): three bins in a row
# on a workbench. The parts are not listed here: record_session drops a seeded random pile into each
# bin per capture (four captures per bin) and plan_session finds grasps in the depth frames by
# graspability. Own layout: bins as in paper_exp1 (0.4 x 0.3 x 0.1 m, yaw -pi/2, the robot facing
# Map +x), 0.5 m apart centre to centre.
name: demo_random
robot:
  urdf: ../robots/fetch/fetch.urdf
  allowed_collisions: ../robots/fetch/allowed_collisions.yaml
  torso_height: 0.38
tables:
  - {id: bench, pose: [0.75, 0.0, 0.55], size: [0.6, 2.0], leg: 0.05}
trays:
  - {id: bin1, pose: [0.62, -0.50, 0.56, 0, 0, -1.5707963267948966]}
  - {id: bin2, pose: [0.62, 0.00, 0.56, 0, 0, -1.5707963267948966]}
  - {id: bin3, pose: [0.62, 0.50, 0.56, 0, 0, -1.5707963267948966]}
start: [-0.8, -1.5, 0.0]
goal: [-0.8, 1.5, 0.0]
sigma: 0.1
