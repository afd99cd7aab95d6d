database: {joint_step: 0}
# Synthetic session written by record_session (seed 1).
name: demo_regular
scenario: scenario.yaml
recordings:
  - tray: tray1
    placement: regular
    tag_images:
      - {image: tray1/tags.png, intrinsics: camera.yaml, camera_pose: [-0.08, -1, 1.05, -2.181522291, 0, -1.570796327]}
    depth_frames:
      - {image: tray1/depth_0.png, intrinsics: camera.yaml, camera_pose: [0.12, -1, 1.45, -2.629736811, 0, -1.570796327], scale: 0.001}
  - tray: tray2
    placement: regular
    tag_images:
      - {image: tray2/tags.png, intrinsics: camera.yaml, camera_pose: [-0.08, -0.5, 1.05, -2.181522291, 0, -1.570796327]}
    depth_frames:
      - {image: tray2/depth_0.png, intrinsics: camera.yaml, camera_pose: [0.12, -0.5, 1.45, -2.629736811, 0, -1.570796327], scale: 0.001}
  - tray: tray3
    placement: regular
    tag_images:
      - {image: tray3/tags.png, intrinsics: camera.yaml, camera_pose: [-0.08, 0.5, 1.05, -2.181522291, 0, -1.570796327]}
    depth_frames:
      - {image: tray3/depth_0.png, intrinsics: camera.yaml, camera_pose: [0.12, 0.5, 1.45, -2.629736811, 0, -1.570796327], scale: 0.001}
  - tray: tray4
    placement: regular
    tag_images:
      - {image: tray4/tags.png, intrinsics: camera.yaml, camera_pose: [-0.08, 1.5, 1.05, -2.181522291, 0, -1.570796327]}
    depth_frames:
      - {image: tray4/depth_0.png, intrinsics: camera.yaml, camera_pose: [0.12, 1.5, 1.45, -2.629736811, 0, -1.570796327], scale: 0.001}
