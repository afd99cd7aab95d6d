#pragma once
// An organised PCD point cloud (PCL's file format) read as a depth image, so that a cloud saved by
// a PCL pipeline can stand wherever a depth frame is accepted (depth_io.h's loadDepth: sessions'
// depth_frames, fit_cuboids, graspability_overlay).
//
// The cloud must be organised: WIDTH x HEIGHT points, one per pixel, row-major (point i is pixel
// u = i % WIDTH, v = i / WIDTH), each with fields x, y, z in the camera's optical frame (x right,
// y down, z forward) [m], as PCL's depth-camera grabbers and pcl::PointCloud<PointXYZ>(w, h)
// write them. The depth of pixel (u, v) is the point's z; NaN points are pixels without data.
// Read with pcl::io::loadPCDFile (ascii, binary and binary_compressed), after our own reading of the
// header: PCL sizes its buffers from the header without a bound, so WIDTH x HEIGHT are checked
// against the image limits, a binary section must hold WIDTH x HEIGHT points, and a
// binary_compressed one must state that many bytes uncompressed and a compressed block inside the
// file, before PCL reads anything.

#include <opencv2/core.hpp>

#include <string>

namespace baseplan::perception {

/// The z of every point of the organised PCD file `path` as a CV_32FC1 image (HEIGHT rows, WIDTH
/// columns), values unchanged (no range conversion). Throws InputError naming the file when it is
/// missing, not a regular file, larger than image_file.h's kMaxImageFileBytes, unreadable by PCL,
/// without x, y, z fields, not organised (HEIGHT 1: "an organised cloud, one point per pixel"), or
/// over the image limits of camera_intrinsics.h.
cv::Mat readPcdDepth(const std::string& path);

}  // namespace baseplan::perception
