#pragma once
// The synthetic cameras of the perception tests and benches: pinholes without distortion whose
// principal point is the image centre ((width - 1) / 2, (height - 1) / 2 in our pixel convention,
// pixel centres at integers). Header-only, so test_utils need not link perception.

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::test {

/// A width x height camera of focal length f [px] (fx = fy), principal point at the centre.
inline perception::CameraIntrinsics centredCamera(int width, int height, double f) {
  perception::CameraIntrinsics K;
  K.width = width;
  K.height = height;
  K.fx = K.fy = f;
  K.cx = (width - 1) / 2.0;
  K.cy = (height - 1) / 2.0;
  return K;
}

/// 640 x 480, f = 525 px: a Primesense-like RGB-D camera (Fetch's head camera).
inline perception::CameraIntrinsics vgaCamera() { return centredCamera(640, 480, 525); }

/// The camera of PCL's real frame_20121214T142255.814212 (../shared/data: the 16-bit depth TIFF
/// and its PCD cloud): 640 x 480, f = 525 px, principal point (320, 240) as PCL's default.
inline perception::CameraIntrinsics pclFrameCamera() {
  perception::CameraIntrinsics K = vgaCamera();
  K.cx = 320;
  K.cy = 240;
  return K;
}

}  // namespace baseplan::test
