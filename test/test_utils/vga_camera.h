#pragma once
// The synthetic camera of the perception tests and benches: 640 x 480, fx = fy = 525 px, principal
// point at the image centre (a Primesense-like RGB-D camera). Header-only, so test_utils need not
// link perception.

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::test {

inline perception::CameraIntrinsics vgaCamera() {
  perception::CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = K.fy = 525;
  K.cx = 319.5;
  K.cy = 239.5;
  return K;
}

}  // namespace baseplan::test
