target_sources(baseplan_perception PRIVATE
  camera_intrinsics.cpp
  depth_image.cpp
  depth_io.cpp
  point_cloud.cpp
  point_cloud_pcl.cpp
)
