find_package(PCL REQUIRED COMPONENTS common io)
# The tests that read images with cv::imread / imdecode (the second method) link imgcodecs;
# perception does not (it loads imgcodecs on demand, src/depth/opencv_decode.h).
find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
find_package(PNG REQUIRED)
baseplan_add_test(test_depth_io SOURCES test_depth_io.cpp test_camera_intrinsics.cpp
                  LIBS baseplan::perception opencv_imgcodecs)
# Our PNG decoder against cv::imdecode on every kind of PNG (written here with libpng), the
# bundled images and the real captures; TIFF and JPEG through imgcodecs loaded on demand.
baseplan_add_test(test_image_decode SOURCES test_image_decode.cpp
                  LIBS baseplan::perception opencv_imgcodecs PNG::PNG)
baseplan_add_test(test_back_projection SOURCES test_back_projection.cpp
                  LIBS baseplan::perception ${PCL_LIBRARIES} NO_PCH)
target_include_directories(test_back_projection SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(test_back_projection PRIVATE ${PCL_DEFINITIONS})
# point_cloud_pcl.h is perception-internal (it exposes PCL types).
target_include_directories(test_back_projection PRIVATE "${PROJECT_SOURCE_DIR}/perception/src")
baseplan_add_test(test_pcd_depth SOURCES test_pcd_depth.cpp
                  LIBS baseplan::perception ${PCL_LIBRARIES} NO_PCH)
target_include_directories(test_pcd_depth SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(test_pcd_depth PRIVATE ${PCL_DEFINITIONS})
