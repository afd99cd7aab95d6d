#pragma once
// Two-finger parallel-jaw hand model for fast graspability evaluation (Domae et al. 2014), in
// metres, and its footprint masks in pixels.
//
// Seen from the camera (top down), at hand rotation theta the finger closing axis points along the
// image direction u = (cos theta, sin theta) (theta = 0: closing along the image x axis, +theta
// turns towards +y, i.e. clockwise on screen). The jaw axis v = (-sin theta, cos theta).
//
//        finger      contact       finger
//       +------+-----------------+------+   ^
//       |      |                 |      |   | finger_width (along v)
//       +------+-----------------+------+   v
//       <----->  <-opening_width->
//     finger_thickness (along u)
//
// Contact mask: the region between the two fingers (opening_width x contact_width, centred; with
// contact_width = finger_width the whole region between the fingers).
// Collision mask: the two finger footprints (finger_thickness x finger_width each), just outside
// it. Masks are built as digital Minkowski sums of two symmetric digital segments (along u and v),
// so they are point symmetric: the masks of theta and theta + 180 degrees are the same set of
// pixels.

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace baseplan::perception {

struct HandModel {
  double opening_width = 0.05;  ///< distance between the inner finger faces when open [m]
  double finger_width = 0.02;   ///< finger extent across the closing axis (along v) [m]
  /// Width (along v) of the contact region that must see the object [m]. 0 = the closing line
  /// between the finger centres: the object must cross it, so a box corner poking into the side of
  /// the region between the fingers does not count (see graspability.h). At most finger_width.
  double contact_width = 0.0;
  double finger_thickness = 0.01;  ///< finger extent along the closing axis (along u) [m]
  double insertion_depth = 0.02;   ///< how far the fingertips go below a level's cut plane [m]

  /// Empty when valid; otherwise names the wrong field.
  std::string validate() const;
};

/// A digital segment or region: integer pixel offsets (dx, dy) from the mask centre.
using PixelOffsets = std::vector<cv::Point>;

/// The hand model's masks in pixels for one rotation, at a given scale [px per m] (fx / z at the
/// working depth z).
struct HandMasks {
  double theta = 0;            ///< hand rotation [rad]
  int half_opening = 0;        ///< contact region half extent along u [px] (covers 2h+1 px)
  int half_width = 0;          ///< finger half extent along v [px]
  int half_contact_width = 0;  ///< contact region half extent along v [px]
  int half_thickness = 0;      ///< finger half extent along u [px]
  cv::Point
      finger_offset;  ///< centre of finger 1 relative to the hand centre [px]; finger 2 at -it

  PixelOffsets seg_u_opening;    ///< digital segment along u, half length half_opening
  PixelOffsets seg_u_thickness;  ///< digital segment along u, half length half_thickness
  PixelOffsets seg_v_width;      ///< digital segment along v, half length half_width
  PixelOffsets seg_v_contact;    ///< digital segment along v, half length half_contact_width

  PixelOffsets contact;    ///< contact region = seg_u_opening (+) seg_v_contact
  PixelOffsets finger;     ///< one finger footprint centred at 0 = seg_u_thickness (+) seg_v_width
  PixelOffsets collision;  ///< both fingers: (finger + finger_offset) u (finger - finger_offset)
};

/// A symmetric, 4-connected digital segment of half length `half` [px] along (cos a, sin a): the
/// offsets round(t (cos a, sin a)) for t in [0, half] in steps of 0.5 px (rounding half away from
/// zero), with a pixel inserted at each diagonal step, and their negatives; duplicates removed.
PixelOffsets digitalSegment(int half, double angle);

/// Digital Minkowski sum {a + b}, duplicates removed, sorted by (y, x).
PixelOffsets minkowskiSum(const PixelOffsets& a, const PixelOffsets& b);

/// Builds the masks of `hand` at rotation theta [rad] with px_per_m pixels per metre.
/// Throws InputError if the hand is invalid or px_per_m <= 0.
HandMasks makeHandMasks(const HandModel& hand, double theta, double px_per_m);

/// A binary CV_8UC1 kernel image (1 inside) of `offsets`, with its anchor (the offset (0, 0)).
cv::Mat offsetsToKernel(const PixelOffsets& offsets, cv::Point* anchor);

}  // namespace baseplan::perception
