#pragma once
// An organised PCD point cloud (PCL's file format) read as a depth image, so that a cloud saved by
// a PCL pipeline can stand wherever a depth frame is accepted (depth_io.h's loadDepth: sessions'
// depth_frames, fit_cuboids, graspability_overlay).
//
// The cloud must be organised: WIDTH x HEIGHT points, one per pixel, row-major (point i is pixel
// u = i % WIDTH, v = i / WIDTH), each with fields x, y, z in the camera's optical frame (x right,
// y down, z forward) [m], as PCL's depth-camera grabbers and pcl::PointCloud<PointXYZ>(w, h)
// write them. The depth of pixel (u, v) is the point's z; NaN points are pixels without data.
// Read by our own reader (DATA ascii, binary and binary_compressed, PCL's three layouts; the z
// field of TYPE F, SIZE 4 or 8), from a file read once: WIDTH x HEIGHT are checked against the
// image limits, and the data section must be large enough for that many points before anything is
// allocated: a binary section must hold WIDTH x HEIGHT points; a binary_compressed one must state
// that many bytes uncompressed (at most 1 GiB, and at most the 88 times its compressed size that
// LZF can reach) and hold an LZF block inside the file that decompresses to exactly that; an ascii
// one must have at least 2 bytes per value, and as many lines of points.

#include <opencv2/core.hpp>

#include <string>

namespace baseplan::perception {

/// The z of every point of the organised PCD file `path` as a CV_32FC1 image (HEIGHT rows, WIDTH
/// columns), values unchanged (no range conversion). Throws InputError naming the file when it is
/// missing, not a regular file, larger than input_file.h's kMaxImageFileBytes, damaged or
/// truncated, without x, y, z fields, with a z that is not a float or double, with POINTS other
/// than WIDTH x HEIGHT, not organised (HEIGHT 1: "an organised cloud, one point per pixel"), or
/// over the image limits of camera_intrinsics.h.
cv::Mat readPcdDepth(const std::string& path);

/// The same for the bytes of a PCD file held in memory; `source` names it in errors.
cv::Mat decodePcdDepth(const std::string& bytes, const std::string& source);

}  // namespace baseplan::perception
