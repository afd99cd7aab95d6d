# Synthetic session written by record_session (seed 1).
name: demo_random
scenario: scenario.yaml
recordings:
  - tray: bin1
    placement: random
    tag_images:
      - {image: bin1/tags.png, intrinsics: camera.yaml, camera_pose: [-0.08, -0.5, 1.05, -2.181522291, 0, -1.570796327]}
    depth_frames:
      - {image: bin1/depth_0.png, intrinsics: camera.yaml, camera_pose: [0.62, -0.5, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin1/depth_1.png, intrinsics: camera.yaml, camera_pose: [0.62, -0.5, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin1/depth_2.png, intrinsics: camera.yaml, camera_pose: [0.62, -0.5, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin1/depth_3.png, intrinsics: camera.yaml, camera_pose: [0.62, -0.5, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
  - tray: bin2
    placement: random
    tag_images:
      - {image: bin2/tags.png, intrinsics: camera.yaml, camera_pose: [-0.08, 0, 1.05, -2.181522291, 0, -1.570796327]}
    depth_frames:
      - {image: bin2/depth_0.png, intrinsics: camera.yaml, camera_pose: [0.62, 0, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin2/depth_1.png, intrinsics: camera.yaml, camera_pose: [0.62, 0, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin2/depth_2.png, intrinsics: camera.yaml, camera_pose: [0.62, 0, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin2/depth_3.png, intrinsics: camera.yaml, camera_pose: [0.62, 0, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
  - tray: bin3
    placement: random
    tag_images:
      - {image: bin3/tags.png, intrinsics: camera.yaml, camera_pose: [-0.08, 0.5, 1.05, -2.181522291, 0, -1.570796327]}
    depth_frames:
      - {image: bin3/depth_0.png, intrinsics: camera.yaml, camera_pose: [0.62, 0.5, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin3/depth_1.png, intrinsics: camera.yaml, camera_pose: [0.62, 0.5, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin3/depth_2.png, intrinsics: camera.yaml, camera_pose: [0.62, 0.5, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
      - {image: bin3/depth_3.png, intrinsics: camera.yaml, camera_pose: [0.62, 0.5, 1.36, -3.141592654, 0, -1.570796327], scale: 0.001}
