#include "baseplan/perception/graspability.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>
#include <thread>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/perception/depth_image.h"

namespace baseplan::perception {
namespace {

constexpr double kQuantum = 1e-4;  // depth quantisation [m] (CV_16U in units of 0.1 mm)
constexpr uint16_t kFar = 65535;   // invalid pixel, treated as far away (nothing there)

uint16_t quantise(double z) {
  return static_cast<uint16_t>(std::clamp<long>(std::lround(z / kQuantum), 1, kFar - 1));
}

// Largest |dx|, |dy| of a set of offsets.
int radius(const PixelOffsets& p) {
  int r = 0;
  for (const auto& q : p) r = std::max({r, std::abs(q.x), std::abs(q.y)});
  return r;
}

// Min filter of a padded CV_16U image over the offsets (cv::erode with their kernel).
cv::Mat minFilter(const cv::Mat& src, const PixelOffsets& offsets) {
  cv::Point anchor;
  const cv::Mat kernel = offsetsToKernel(offsets, &anchor);
  cv::Mat dst;
  cv::erode(src, dst, kernel, anchor, 1, cv::BORDER_CONSTANT, cv::Scalar(kFar));
  return dst;
}

// The window of a padded image (padding pad) that corresponds to the original image shifted by o:
// out(x) = padded(x + o + pad).
cv::Mat shifted(const cv::Mat& padded, int pad, cv::Point o, cv::Size size) {
  return padded(cv::Rect(pad + o.x, pad + o.y, size.width, size.height));
}

struct Candidate {
  int x, y, k, level;
  uint8_t value;
};

}  // namespace

std::string GraspabilityOptions::validate() const {
  std::ostringstream s;
  if (const std::string e = hand.validate(); !e.empty())
    s << "hand: " << e;
  else if (threads < 0)
    s << "threads must be >= 0, got " << threads;
  else if (num_rotations < 1)
    s << "num_rotations must be >= 1, got " << num_rotations;
  else if (!std::isfinite(theta_offset))
    s << "theta_offset must be finite, got " << theta_offset;
  else if (num_levels < 1)
    s << "num_levels must be >= 1, got " << num_levels;
  else if (!(level_step > 0) || !std::isfinite(level_step))
    s << "level_step must be > 0 [m], got " << level_step;
  else if (!(top_quantile >= 0 && top_quantile < 1))
    s << "top_quantile must be in [0, 1), got " << top_quantile;
  else if (!(working_depth >= 0) || !std::isfinite(working_depth))
    s << "working_depth must be >= 0 [m] (0 = automatic), got " << working_depth;
  else if (!(smoothing_sigma >= 0) || !std::isfinite(smoothing_sigma))
    s << "smoothing_sigma must be >= 0 [m], got " << smoothing_sigma;
  else if (!(nms_radius >= 0) || !std::isfinite(nms_radius))
    s << "nms_radius must be >= 0 [m], got " << nms_radius;
  else if (!(min_score > 0 && min_score <= 1))
    s << "min_score must be in (0, 1], got " << min_score;
  else if (max_grasps < 0)
    s << "max_grasps must be >= 0, got " << max_grasps;
  else if (!roi_mask.empty() && roi_mask.type() != CV_8UC1)
    s << "roi_mask must be CV_8UC1, got type " << roi_mask.type();
  return s.str();
}

std::string GraspUnionOptions::validate() const {
  std::ostringstream s;
  if (!(position_tolerance >= 0))
    s << "position_tolerance must be >= 0 [m], got " << position_tolerance;
  else if (!(angle_tolerance >= 0))
    s << "angle_tolerance must be >= 0 [rad], got " << angle_tolerance;
  return s.str();
}

Eigen::Isometry3d graspPoseInCamera(const CameraIntrinsics& intrinsics, double u, double v,
                                    double theta, double z) {
  Eigen::Matrix3d R;
  const Eigen::Vector3d x(0, 0, 1);                              // approach: camera +z
  const Eigen::Vector3d y(std::cos(theta), std::sin(theta), 0);  // closing axis
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = intrinsics.backProject(u, v, z);
  return X;
}

GraspabilityResult evaluateGraspability(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                        const GraspabilityOptions& options, bool keep_maps) {
  const std::string src = "evaluateGraspability";
  checkDepthImage(depth, intrinsics, src);
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field(src, "options", "valid options", e);
  if (!options.roi_mask.empty() && options.roi_mask.size() != depth.size())
    throw InputError::field(
        src, "options.roi_mask", "the depth image's size",
        std::to_string(options.roi_mask.cols) + "x" + std::to_string(options.roi_mask.rows));

  const cv::Size size = depth.size();
  // ROI of grasp centres.
  cv::Mat roi;
  if (!options.roi_mask.empty()) {
    roi = options.roi_mask;
  } else {
    roi = cv::Mat(size, CV_8UC1, cv::Scalar(options.roi_rect.area() > 0 ? 0 : 255));
    if (options.roi_rect.area() > 0) roi(options.roi_rect & cv::Rect({0, 0}, size)).setTo(255);
  }

  // Quantised depth (contact: invalid = far) and obstacle depth (invalid = far or 0 = obstacle);
  // statistics of the valid depth in the ROI (every second pixel in each direction).
  cv::Mat q(size, CV_16UC1), q_obs;
  std::vector<float> samples;
  for (int y = 0; y < size.height; ++y) {
    const float* d = depth.ptr<float>(y);
    const uint8_t* r = roi.ptr<uint8_t>(y);
    uint16_t* o = q.ptr<uint16_t>(y);
    for (int x = 0; x < size.width; ++x) {
      const bool valid = std::isfinite(d[x]) && d[x] > 0;
      o[x] = valid ? quantise(d[x]) : kFar;
      if (valid && r[x] && ((x | y) & 1) == 0) samples.push_back(d[x]);
    }
  }
  if (options.invalid_is_obstacle) {
    q_obs = q.clone();
    q_obs.setTo(0, q == kFar);
  } else {
    q_obs = q;
  }

  GraspabilityResult result;
  if (samples.empty()) {
    result.status = GraspabilityResult::Status::NoValidDepth;
    result.message = "no valid depth pixel inside the ROI";
    return result;
  }
  auto quantile = [&](double p) {
    const size_t i = std::min(samples.size() - 1, static_cast<size_t>(p * samples.size()));
    std::nth_element(samples.begin(), samples.begin() + i, samples.end());
    return static_cast<double>(samples[i]);
  };
  result.z_top = quantile(options.top_quantile);
  result.working_depth = options.working_depth > 0 ? options.working_depth : quantile(0.5);
  result.px_per_m = std::sqrt(intrinsics.fx * intrinsics.fy) / result.working_depth;
  const int nl = options.num_levels, nr = options.num_rotations;
  std::vector<uint16_t> q_cut(nl), q_tip(nl);
  const long q_ins = std::lround(options.hand.insertion_depth / kQuantum);
  for (int i = 0; i < nl; ++i) {
    result.cut_depths.push_back(result.z_top + (i + 1) * options.level_step);
    q_cut[i] = quantise(result.cut_depths[i]);
    q_tip[i] = static_cast<uint16_t>(std::min<long>(q_cut[i] + q_ins, kFar - 1));
  }

  std::vector<HandMasks> masks;
  int pad = 0;
  for (int k = 0; k < nr; ++k) {
    result.thetas.push_back(options.theta_offset + M_PI * k / nr);
    masks.push_back(makeHandMasks(options.hand, result.thetas[k], result.px_per_m));
    pad = std::max({pad, radius(masks[k].contact), radius(masks[k].collision)});
  }
  cv::Mat q_pad, q_obs_pad;
  if (options.method == GraspabilityOptions::Method::MinFilter) {
    cv::copyMakeBorder(q, q_pad, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(kFar));
    if (options.invalid_is_obstacle)
      cv::copyMakeBorder(q_obs, q_obs_pad, pad, pad, pad, pad, cv::BORDER_CONSTANT,
                         cv::Scalar(kFar));
    else
      q_obs_pad = q_pad;
  }

  const double sigma_px = options.smoothing_sigma * result.px_per_m;
  const int box_width =
      2 * static_cast<int>(std::lround((std::sqrt(4.0 * sigma_px * sigma_px + 1.0) - 1.0) / 2.0)) +
      1;
  const int nms_px = static_cast<int>(std::lround(options.nms_radius * result.px_per_m));
  const cv::Mat nms_kernel =
      cv::getStructuringElement(cv::MORPH_RECT, {2 * nms_px + 1, 2 * nms_px + 1});
  const uint8_t min_value = static_cast<uint8_t>(std::ceil(options.min_score * 255.0 - 1e-9));
  std::vector<Candidate> candidates;
  if (keep_maps) result.graspable.resize(nr * nl);

  // One rotation: its candidates (in scan order) and, with keep_maps, its graspable maps. The
  // rotations are independent and run on up to options.threads threads; the candidates are joined
  // in rotation order, so the result does not depend on the thread count.
  std::vector<std::vector<Candidate>> per_rotation(nr);
  auto rotation = [&](int k) {
    std::vector<Candidate>& found = per_rotation[k];
    cv::Mat g, s, best, best_level;
    const HandMasks& m = masks[k];
    cv::Mat min_contact, min_collision;
    cv::Mat contact_kernel, collision_kernel;
    cv::Point contact_anchor, collision_anchor;
    if (options.method == GraspabilityOptions::Method::MinFilter) {
      // Contact = seg_u (+) seg_v, so its min filter is two 1D min filters; same for a finger.
      const cv::Mat c = minFilter(minFilter(q_pad, m.seg_u_opening), m.seg_v_contact);
      min_contact = shifted(c, pad, {0, 0}, size);
      const cv::Mat f = minFilter(minFilter(q_obs_pad, m.seg_u_thickness), m.seg_v_width);
      cv::min(shifted(f, pad, m.finger_offset, size), shifted(f, pad, -m.finger_offset, size),
              min_collision);
    } else {
      offsetsToKernel(m.contact, &contact_anchor).convertTo(contact_kernel, CV_32F);
      offsetsToKernel(m.collision, &collision_anchor).convertTo(collision_kernel, CV_32F);
    }
    best = cv::Mat::zeros(size, CV_8UC1);
    best_level = cv::Mat::zeros(size, CV_8UC1);
    // MinFilter: a pixel graspable at some level has contact at the deepest cut and no collision
    // at the shallowest tip (both grow with the level), so every level's graspable pixels lie in
    // the bounding box `cand` of those: the maps are computed there only (zero outside).
    const bool min_filter = options.method == GraspabilityOptions::Method::MinFilter;
    cv::Rect cand({0, 0}, size);
    if (min_filter) {
      const uint16_t cut = q_cut[nl - 1], tip = q_tip[0];
      int x0 = size.width, x1 = -1, y0 = size.height, y1 = -1;
      for (int y = 0; y < size.height; ++y) {
        const uint16_t* c = min_contact.ptr<uint16_t>(y);
        const uint16_t* f = min_collision.ptr<uint16_t>(y);
        for (int x = 0; x < size.width; ++x)
          if (c[x] < cut && f[x] >= tip) {
            x0 = std::min(x0, x), x1 = std::max(x1, x);
            y0 = std::min(y0, y), y1 = y;
          }
      }
      cand = x1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    }
    std::vector<cv::Mat> level_maps(nl);
    for (int i = 0; i < nl; ++i) {
      g = level_maps[i] = cv::Mat::zeros(size, CV_8UC1);
      if (min_filter) {
        // Graspable = contact (*) O_i > 0 and not collision (*) C_i > 0, in one pass.
        const uint16_t cut = q_cut[i], tip = q_tip[i];
        for (int y = cand.y; y < cand.y + cand.height; ++y) {
          const uint16_t* c = min_contact.ptr<uint16_t>(y);
          const uint16_t* f = min_collision.ptr<uint16_t>(y);
          uint8_t* o = g.ptr<uint8_t>(y);
          for (int x = cand.x; x < cand.x + cand.width; ++x)
            o[x] = (c[x] < cut && f[x] >= tip) ? 255 : 0;
        }
      } else {
        cv::Mat object_map = (q < q_cut[i]) / 255, obstacle_map = (q_obs < q_tip[i]) / 255;
        cv::Mat a, b, of, cf;
        object_map.convertTo(of, CV_32F);
        obstacle_map.convertTo(cf, CV_32F);
        cv::filter2D(of, a, CV_32F, contact_kernel, contact_anchor, 0, cv::BORDER_CONSTANT);
        cv::filter2D(cf, b, CV_32F, collision_kernel, collision_anchor, 0, cv::BORDER_CONSTANT);
        cv::bitwise_and(a > 0.5, ~(b > 0.5), g);
      }
      if (keep_maps) result.graspable[k * nl + i] = g / 255;
      // Smoothing and the best-level update only where the smoothed map can be non-zero: the
      // graspable pixels' bounding box grown by the smoothing's reach. Outside it the map is 0
      // and cannot beat `best`, so the result is the same as over the whole image.
      if (cand.area() == 0) continue;
      const cv::Rect bbox = cv::boundingRect(g(cand)) + cand.tl();
      if (bbox.area() == 0) continue;
      const int reach = box_width > 1 ? 3 * (box_width / 2) : 0;
      const cv::Rect r = cv::Rect(bbox.x - reach, bbox.y - reach, bbox.width + 2 * reach,
                                  bbox.height + 2 * reach) &
                         cv::Rect({0, 0}, size);
      // Gaussian smoothing approximated by three box filters of width w (variance 3 (w^2 - 1) / 12
      // = sigma^2): O(1) per pixel whatever sigma, several times faster than cv::GaussianBlur here.
      if (box_width > 1) {
        const int border = cv::BORDER_CONSTANT | cv::BORDER_ISOLATED;
        cv::blur(g(r), s, {box_width, box_width}, {-1, -1}, border);
        cv::blur(s, s, {box_width, box_width}, {-1, -1}, border);
        cv::blur(s, s, {box_width, box_width}, {-1, -1}, border);
      } else {
        s = g(r);
      }
      // Per pixel, the level of highest smoothed graspability (ties: the higher level).
      for (int y = 0; y < r.height; ++y) {
        const uint8_t* v = s.ptr<uint8_t>(y);
        uint8_t* b = best.ptr<uint8_t>(r.y + y) + r.x;
        uint8_t* l = best_level.ptr<uint8_t>(r.y + y) + r.x;
        for (int x = 0; x < r.width; ++x) {
          const bool grows = v[x] > b[x];
          b[x] = grows ? v[x] : b[x];
          l[x] = grows ? static_cast<uint8_t>(i) : l[x];
        }
      }
    }
    // Local maxima of the best map inside the ROI, graspable at their level.
    cv::Mat dil;
    cv::dilate(best, dil, nms_kernel);
    for (int y = 0; y < size.height; ++y) {
      const uint8_t* b = best.ptr<uint8_t>(y);
      const uint8_t* d = dil.ptr<uint8_t>(y);
      const uint8_t* r = roi.ptr<uint8_t>(y);
      const uint8_t* l = best_level.ptr<uint8_t>(y);
      for (int x = 0; x < size.width; ++x) {
        if (b[x] >= min_value && b[x] == d[x] && r[x] && level_maps[l[x]].at<uint8_t>(y, x))
          found.push_back({x, y, k, l[x], b[x]});
      }
    }
  };
  const int threads = std::max(
      1, std::min(nr, options.threads > 0 ? options.threads
                                          : static_cast<int>(std::thread::hardware_concurrency())));
  if (threads == 1) {
    for (int k = 0; k < nr; ++k) rotation(k);
  } else {
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        for (int k = next++; k < nr; k = next++) rotation(k);
      });
    for (std::thread& t : pool) t.join();
  }
  for (const auto& c : per_rotation) candidates.insert(candidates.end(), c.begin(), c.end());

  // Best first; suppress a candidate near an accepted one of the same rotation (plateaus).
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     if (a.value != b.value) return a.value > b.value;
                     if (a.level != b.level) return a.level < b.level;
                     return a.y != b.y ? a.y < b.y : (a.x != b.x ? a.x < b.x : a.k < b.k);
                   });
  std::vector<Candidate> kept;
  const int r2 = nms_px * nms_px;
  for (const auto& c : candidates) {
    bool dup = false;
    for (const auto& a : kept) {
      const int dx = a.x - c.x, dy = a.y - c.y;
      if (a.k == c.k && dx * dx + dy * dy <= r2) {
        dup = true;
        break;
      }
    }
    if (dup) continue;
    kept.push_back(c);
    if (options.max_grasps > 0 && static_cast<int>(kept.size()) >= options.max_grasps) break;
  }
  for (const auto& c : kept) {
    ImageGrasp g2;
    g2.u = c.x;
    g2.v = c.y;
    g2.theta = result.thetas[c.k];
    g2.level = c.level;
    g2.cut_depth = result.cut_depths[c.level];
    g2.score = c.value / 255.0;
    g2.opening_width = options.hand.opening_width;
    g2.X_CameraGrasp = graspPoseInCamera(intrinsics, g2.u, g2.v, g2.theta,
                                         g2.cut_depth + options.hand.insertion_depth);
    result.grasps.push_back(g2);
  }
  if (result.grasps.empty()) {
    result.status = GraspabilityResult::Status::NoGrasp;
    result.message = "no graspable position (score >= " + std::to_string(options.min_score) +
                     ") at any rotation and level";
  } else {
    result.message = std::to_string(result.grasps.size()) + " grasps";
  }
  return result;
}

grasp::GraspSet uniteGraspSets(const std::vector<GraspCapture>& captures,
                               const std::string& object_id, const GraspUnionOptions& options) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field("uniteGraspSets", "options", "valid options", e);
  grasp::GraspSet set;
  set.object_id = object_id;
  Eigen::Matrix3d flip = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const auto& capture : captures) {
    std::vector<const ImageGrasp*> order;
    for (const auto& g : capture.grasps) order.push_back(&g);
    std::stable_sort(order.begin(), order.end(),
                     [](const ImageGrasp* a, const ImageGrasp* b) { return a->score > b->score; });
    for (const ImageGrasp* g : order) {
      const Eigen::Isometry3d X_TG = capture.X_TrayCamera * g->X_CameraGrasp;
      bool merged = false;
      for (auto& kept : set.grasps) {
        const Eigen::Isometry3d& K = kept.X_ObjectGrasp;
        if ((K.translation() - X_TG.translation()).norm() > options.position_tolerance) continue;
        const double a = std::min(rotationDistance(K.linear(), X_TG.linear()),
                                  rotationDistance(K.linear(), X_TG.linear() * flip));
        if (a > options.angle_tolerance) continue;
        if (g->score > kept.score) {
          kept.X_ObjectGrasp = X_TG;
          kept.score = g->score;
          kept.opening_width = g->opening_width;
        }
        merged = true;
        break;
      }
      if (!merged) set.grasps.push_back({X_TG, g->opening_width, g->score});
    }
  }
  return set;
}

const char* toString(GraspabilityResult::Status status) {
  switch (status) {
    case GraspabilityResult::Status::Ok:
      return "ok";
    case GraspabilityResult::Status::NoValidDepth:
      return "no_valid_depth";
    case GraspabilityResult::Status::NoGrasp:
      return "no_grasp";
  }
  return "?";
}

}  // namespace baseplan::perception
