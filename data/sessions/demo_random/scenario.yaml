# Scenario of this session, written by record_session from demo_random.yaml.
# Regular trays keep their objects (ground truth); random bins list none (their piles
# are in ground_truth.json).
name: demo_random
robot:
  urdf: ../../robots/fetch/fetch.urdf
  allowed_collisions: ../../robots/fetch/allowed_collisions.yaml
  torso_height: 0.38
tables:
  - {id: bench, pose: [0.75, 0.0, 0.55], size: [0.6, 2.0], leg: 0.05}
trays:
  - {id: bin1, pose: [0.62, -0.50, 0.56, 0, 0, -1.5707963267948966], tag: {id: 1, size: 0.08, pose: [0, -0.04, -0.1505, -1.570796327, 0, 0]}}
  - {id: bin2, pose: [0.62, 0.00, 0.56, 0, 0, -1.5707963267948966], tag: {id: 2, size: 0.08, pose: [0, -0.04, -0.1505, -1.570796327, 0, 0]}}
  - {id: bin3, pose: [0.62, 0.50, 0.56, 0, 0, -1.5707963267948966], tag: {id: 3, size: 0.08, pose: [0, -0.04, -0.1505, -1.570796327, 0, 0]}}
start: [-0.8, -1.5, 0.0]
goal: [-0.8, 1.5, 0.0]
sigma: 0.1
