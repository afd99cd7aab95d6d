# Two modules on top of core:
#  - baseplan::perception — depth data, synthetic rendering, cuboid fitting, graspability, AprilTag,
#    OctoMap, session recording. Depends on core's common, grasp, scene and io only; PCL and
#    AprilTag stay in its sources (OpenCV and OctoMap types are part of its API).
#  - baseplan::session — the recorded-session pipeline (perception → regions → plan → report), on
#    top of perception and core's pipeline.
# Only PCL's common and sample_consensus libraries: a tool's start-up time grows with every shared
# library it loads (each one's symbols are looked up across all the others), and PCL's io and
# segmentation libraries, with what they load (VTK, OpenNI, libusb, …), cost 0.3 s at every start
# of plan_session. PCD files are read by our own reader (src/depth/pcd_depth.cpp).
find_package(PCL REQUIRED COMPONENTS common sample_consensus)
# imgcodecs is not linked: PNG is decoded by libpng (src/depth/png_decode.cpp), and imgcodecs, which
# loads GDAL and about 110 other libraries (0.1 s at every start), is loaded by dlopen when a TIFF
# or JPEG is read (src/depth/opencv_decode.cpp). Its target gives the soname to load.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(PNG REQUIRED)
find_package(apriltag REQUIRED)
find_package(Ceres REQUIRED)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

set(src "${CMAKE_CURRENT_SOURCE_DIR}/src")
baseplan_add_module(perception
  INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include"
  SOURCES
    ${src}/cuboid/plane_fit.cpp ${src}/cuboid/cuboid_fit.cpp ${src}/cuboid/library_messages.cpp
    ${src}/depth/camera_intrinsics.cpp ${src}/depth/depth_image.cpp ${src}/depth/depth_io.cpp
    ${src}/depth/image_file.cpp ${src}/depth/lzf_decompress.cpp ${src}/depth/opencv_decode.cpp
    ${src}/depth/pcd_depth.cpp ${src}/depth/png_decode.cpp
    ${src}/depth/point_cloud.cpp ${src}/depth/point_cloud_pcl.cpp
    ${src}/graspability/autolab_calib.cpp ${src}/graspability/bin_interior.cpp
    ${src}/graspability/graspability.cpp ${src}/graspability/graspability_overlay.cpp
    ${src}/graspability/hand_model.cpp
    ${src}/octomap/octomap_builder.cpp
    ${src}/recorder/session_recorder.cpp
    ${src}/render/render_scene.cpp ${src}/render/depth_renderer.cpp
    ${src}/tags/tag36h11_code.cpp ${src}/tags/tag_detector.cpp ${src}/tags/tag_image_refine.cpp
    ${src}/tags/tag_pose.cpp ${src}/tags/tag_renderer.cpp ${src}/tags/tray_localizer.cpp
  PUBLIC baseplan::common baseplan::grasp baseplan::scene baseplan::io opencv_core opencv_imgproc
         opencv_calib3d
         ${OCTOMAP_LIBRARIES}
  PRIVATE ${PCL_LIBRARIES} apriltag::apriltag apriltag::apriltag-utils Ceres::ceres yaml-cpp
          nlohmann_json::nlohmann_json PNG::PNG ${CMAKE_DL_LIBS})
target_include_directories(baseplan_perception SYSTEM PUBLIC
  $<BUILD_INTERFACE:${OCTOMAP_INCLUDE_DIRS}>)
target_include_directories(baseplan_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(baseplan_perception PRIVATE ${PCL_DEFINITIONS}
  "BASEPLAN_IMGCODECS_SONAME=\"$<TARGET_SONAME_FILE_NAME:opencv_imgcodecs>\"")

baseplan_add_module(session
  INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include"
  SOURCES ${src}/session/session_perception.cpp ${src}/session/session_plan.cpp
          ${src}/session/session_report.cpp ${src}/session/fill_level_experiment.cpp
          ${src}/session/session_overlays.cpp
  PUBLIC baseplan::perception baseplan::pipeline
  PRIVATE baseplan::report nlohmann_json::nlohmann_json)
