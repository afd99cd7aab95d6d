target_sources(baseplan_perception PRIVATE
  tag36h11_code.cpp
  tag_detector.cpp
  tag_image_refine.cpp
  tag_pose.cpp
  tag_renderer.cpp
  tray_localizer.cpp
)
