#include "baseplan/session/session_perception.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <thread>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/graspability_overlay.h"
#include "baseplan/perception/image_file.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/scene/random_bin_targets.h"
#include "baseplan/session/session_overlays.h"

namespace baseplan::session {

using namespace perception;
namespace {

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

class IntrinsicsCache {
 public:
  const CameraIntrinsics& get(const std::string& path) {
    auto it = cache_.find(path);
    if (it == cache_.end()) it = cache_.emplace(path, loadCameraIntrinsics(path)).first;
    return it->second;
  }

 private:
  std::map<std::string, CameraIntrinsics> cache_;
};

cv::Mat loadGrey(const std::string& path, const CameraIntrinsics& K) {
  cv::Mat image = readImageFile(path, cv::IMREAD_GRAYSCALE, "tag image");
  if (image.cols != K.width || image.rows != K.height)
    throw InputError::field(
        path, "image size",
        std::to_string(K.width) + " x " + std::to_string(K.height) + " (the intrinsics)",
        std::to_string(image.cols) + " x " + std::to_string(image.rows));
  return image;
}

// Projects tray-frame points into an image; false when a point is behind the camera.
bool projectPoints(const std::vector<Eigen::Vector3d>& p_Tray,
                   const Eigen::Isometry3d& X_TrayCamera, const CameraIntrinsics& K,
                   std::vector<cv::Point>& pixels) {
  pixels.clear();
  const Eigen::Isometry3d X_CameraTray = X_TrayCamera.inverse();
  for (const Eigen::Vector3d& p : p_Tray) {
    const Eigen::Vector3d c = X_CameraTray * p;
    if (c.z() <= 1e-6) return false;
    const Eigen::Vector2d uv = K.project(c);
    pixels.emplace_back(static_cast<int>(std::lround(uv.x())),
                        static_cast<int>(std::lround(uv.y())));
  }
  return true;
}

// The tray's opening (the inner rectangle at the walls' top), shrunk by `margin`, as an image mask.
cv::Mat binOpeningMask(const scene::Tray& tray, const Eigen::Isometry3d& X_TrayCamera,
                       const CameraIntrinsics& K, double margin) {
  const double hx = tray.innerHalfExtents().x() - margin;
  const double hy = tray.innerHalfExtents().y() - margin;
  const double z_floor = 0.0;
  cv::Mat mask = cv::Mat::zeros(K.height, K.width, CV_8UC1);
  if (hx <= 0 || hy <= 0) return mask;
  // The opening seen from the camera: the intersection of the inner rectangle at the floor and at
  // the rim, so that grasp centres near a wall, hidden by it or on it, are excluded.
  cv::Mat both = cv::Mat::zeros(K.height, K.width, CV_8UC1) + 255;
  for (double z : {z_floor, tray.rimHeight()}) {
    std::vector<cv::Point> px;
    if (!projectPoints({{-hx, -hy, z}, {hx, -hy, z}, {hx, hy, z}, {-hx, hy, z}}, X_TrayCamera, K,
                       px))
      return mask;
    cv::Mat m = cv::Mat::zeros(K.height, K.width, CV_8UC1);
    cv::fillConvexPoly(m, px, cv::Scalar(255));
    both &= m;
  }
  return both;
}

// Removes the grasps whose centre, in the tray frame, lies outside the bin's inner volume (walls
// and floor with `slack`, up to `pile_above_rim` above the rim). Returns how many it removed.
int dropGraspsOutsideBin(const scene::Tray& tray, const Eigen::Isometry3d& X_TrayCamera,
                         double pile_above_rim, double slack, std::vector<ImageGrasp>& grasps) {
  const double hx = tray.innerHalfExtents().x() + slack;
  const double hy = tray.innerHalfExtents().y() + slack;
  const double z_top = tray.rimHeight() + pile_above_rim + slack;
  const auto outside = [&](const ImageGrasp& g) {
    const Eigen::Vector3d p = X_TrayCamera * g.X_CameraGrasp.translation();
    return !(std::abs(p.x()) <= hx && std::abs(p.y()) <= hy && p.z() >= -slack && p.z() <= z_top);
  };
  const auto kept = std::remove_if(grasps.begin(), grasps.end(), outside);
  const int removed = static_cast<int>(grasps.end() - kept);
  grasps.erase(kept, grasps.end());
  return removed;
}

Eigen::Isometry3d averagePoses(const std::vector<Eigen::Isometry3d>& poses) {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  std::vector<Eigen::Matrix3d> rotations;
  for (const auto& X : poses) {
    t += X.translation();
    rotations.push_back(X.linear());
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = averageRotations(rotations);
  X.translation() = t / static_cast<double>(poses.size());
  return X;
}

// Localises a tray from its tag images with `detector` (made from options.tags once per session:
// building the tag family's decode table is most of a detector's cost). Returns false (and the
// reason in tp.message) when no image shows the tray's tag.
bool localiseTray(const scene::Tray& tray, const io::TrayRecording& rec,
                  const SessionPerceptionOptions& options, const TagDetector& detector,
                  IntrinsicsCache& intrinsics, TrayPerception& tp) {
  if (tray.tag_id < 0) {
    tp.message = "tray " + tray.id + ": the scenario gives it no tag (tag: {id, pose})";
    return false;
  }
  const TrayLocalizer localizer({{tray.tag_id, TrayTag{tray.tag_size, tray.X_TagTray}}},
                                options.localizer);
  std::vector<Eigen::Isometry3d> estimates;
  std::string failures;
  for (const io::CameraFrame& frame : rec.tag_images) {
    const CameraIntrinsics& K = intrinsics.get(frame.intrinsics);
    const cv::Mat grey = loadGrey(frame.image, K);
    const std::vector<TagDetection> detections = detector.detect(grey);
    const TrayLocalization loc =
        localizer.localize(detections, K, frame.X_MapCamera, Eigen::Isometry3d::Identity(), grey);
    tp.tags_detected += static_cast<int>(loc.tag_poses.size());
    for (const TagPose& pose : loc.tag_poses) tp.tags_refined_on_image += pose.image.ok() ? 1 : 0;
    if (loc.ok()) {
      estimates.push_back(loc.X_MapTray);
    } else {
      failures += (failures.empty() ? "" : "; ") + fileName(frame.image) + ": " + loc.message;
    }
    if (options.overlays)
      tp.overlays.emplace_back(
          tray.id + "_tags_" + std::to_string(tp.overlays.size()) + ".png",
          drawTagOverlay(grey, detections, tray.tag_id, loc.tag_poses, K, 0.75 * tray.tag_size));
  }
  if (estimates.empty()) {
    tp.message = "tray " + tray.id + ": tag " + std::to_string(tray.tag_id) + " not localised (" +
                 failures + ")";
    return false;
  }
  tp.X_MapTray = averagePoses(estimates);
  tp.correction_m = (tp.X_MapTray.translation() - tray.X_MapTray.translation()).norm();
  tp.correction_rad = rotationDistance(tp.X_MapTray.linear(), tray.X_MapTray.linear());
  return true;
}

// Regular tray: boxes fitted in every depth frame, merged across frames.
// The depth image of a recorded frame, in metres.
cv::Mat loadFrameDepth(const io::CameraFrame& frame, const CameraIntrinsics& K) {
  DepthLoadOptions load;
  load.scale = frame.depth_scale;
  return loadDepth(frame.image, K, load);
}

bool perceiveRegular(scene::Tray& tray, const io::TrayRecording& rec,
                     const SessionPerceptionOptions& options, IntrinsicsCache& intrinsics,
                     TrayPerception& tp) {
  const Eigen::Vector2d inner(tray.size.x() - 2 * tray.wall_thickness,
                              tray.size.y() - 2 * tray.wall_thickness);
  std::string fit_messages;  // "depth_0.png: <why no box>; ..." for a tray without boxes
  for (const io::CameraFrame& frame : rec.depth_frames) {
    const CameraIntrinsics& K = intrinsics.get(frame.intrinsics);
    const cv::Mat depth = loadFrameDepth(frame, K);
    const Eigen::Isometry3d X_TrayCamera = tp.X_MapTray.inverse() * frame.X_MapCamera;
    const CuboidFitResult fit = fitCuboids(depth, K, X_TrayCamera, inner, options.cuboids);
    if (fit.cuboids.empty())
      fit_messages +=
          (fit_messages.empty() ? "" : "; ") + fileName(frame.image) + ": " + fit.message;
    std::vector<std::string> ids;  // each fitted box's object id (the first frame's box it repeats)
    for (const FittedCuboid& box : fit.cuboids) {
      int same = -1;
      for (size_t k = 0; k < tp.cuboids.size() && same < 0; ++k)
        if ((tp.cuboids[k].X_TrayBox.translation() - box.X_TrayBox.translation()).norm() <
            options.box_merge_distance)
          same = static_cast<int>(k);
      if (same < 0) {
        same = static_cast<int>(tp.cuboids.size());
        tp.cuboids.push_back(box);
      }
      ids.push_back("box" + std::to_string(same));
    }
    if (options.overlays)
      tp.overlays.emplace_back(tray.id + "_boxes_" + std::to_string(tp.overlays.size()) + ".png",
                               drawBoxOverlay(depth, fit.cuboids, ids, X_TrayCamera, K));
  }
  if (tp.cuboids.empty()) {
    tp.message = "tray " + tray.id + ": no box found in its depth frames (" + fit_messages + ")";
    return false;
  }
  tray.objects.clear();
  tray.target_objects.clear();
  for (size_t i = 0; i < tp.cuboids.size(); ++i) {
    scene::TrayObject object;
    object.id = tray.id + "/box" + std::to_string(i);
    object.X_TrayObject = tp.cuboids[i].X_TrayBox;
    object.size = tp.cuboids[i].size;
    tray.objects.push_back(object);
  }
  tp.targets = static_cast<int>(tray.objects.size());
  tp.message = "tray " + tray.id + ": " + std::to_string(tp.targets) + " boxes";
  return true;
}

// Random bin: graspability in every frame, united in the tray frame, grouped into targets.
bool perceiveRandom(scene::Tray& tray, const io::TrayRecording& rec,
                    const io::SessionGraspability& graspability,
                    const SessionPerceptionOptions& options, IntrinsicsCache& intrinsics,
                    TrayPerception& tp, std::vector<grasp::GraspSet>& group_grasps) {
  std::vector<GraspCapture> captures;
  for (const io::CameraFrame& frame : rec.depth_frames) {
    const CameraIntrinsics& K = intrinsics.get(frame.intrinsics);
    const cv::Mat depth = loadFrameDepth(frame, K);
    const Eigen::Isometry3d X_TrayCamera = tp.X_MapTray.inverse() * frame.X_MapCamera;
    GraspabilityOptions g = options.graspability;
    if (graspability.levels > 0) g.num_levels = graspability.levels;
    if (graspability.level_step > 0) g.level_step = graspability.level_step;
    g.roi_mask = binOpeningMask(tray, X_TrayCamera, K, 0.5 * g.hand.opening_width);
    GraspabilityResult result = evaluateGraspability(depth, K, g);
    const double pile_above_rim =
        graspability.pile_above_rim >= 0 ? graspability.pile_above_rim : options.pile_above_rim;
    tp.grasps_outside_bin.push_back(
        dropGraspsOutsideBin(tray, X_TrayCamera, pile_above_rim, options.bin_slack, result.grasps));
    tp.grasps_per_capture.push_back(static_cast<int>(result.grasps.size()));
    captures.push_back({result.grasps, X_TrayCamera});
    if (options.overlays) {
      GraspCaptureView view;
      view.overlay = tp.overlays.size();
      view.depth = depth;
      view.result = result;
      view.result.graspable.clear();
      view.roi = g.roi_mask;
      view.hand = g.hand;
      for (const ImageGrasp& grasp : result.grasps)
        view.group_ids.push_back(scene::randomBinGroupId(
            X_TrayCamera * grasp.X_CameraGrasp.translation(), tray.id + "/", options.targets));
      tp.overlays.emplace_back(tray.id + "_grasps_" + std::to_string(tp.overlays.size()) + ".png",
                               drawGraspOverlay(depth, result, g.hand, g.roi_mask, {}));
      tp.grasp_views.push_back(std::move(view));
    }
  }
  const grasp::GraspSet united = uniteGraspSets(captures, tray.id, options.grasp_union);
  tp.united_grasps = static_cast<int>(united.grasps.size());
  const int outside =
      std::accumulate(tp.grasps_outside_bin.begin(), tp.grasps_outside_bin.end(), 0);
  const std::string outside_note =
      outside == 0 ? std::string()
                   : " (" + std::to_string(outside) +
                         " grasp(s) outside the bin dropped: their centres lie beyond its walls, "
                         "below its floor or more than pile_above_rim above its rim)";
  if (united.grasps.empty()) {
    tp.message = "tray " + tray.id + ": no grasp found in its depth frames" + outside_note;
    return false;
  }
  const scene::RandomBinTargets targets =
      scene::randomBinTargets(united, tray.id + "/", options.targets);
  tray.objects = targets.objects;
  tray.target_objects.clear();
  group_grasps = targets.grasps;
  tp.targets = static_cast<int>(targets.objects.size());
  tp.message = "tray " + tray.id + ": " + std::to_string(tp.united_grasps) + " grasps in " +
               std::to_string(tp.targets) + " groups" + outside_note;
  return true;
}

}  // namespace

std::string SessionPerceptionOptions::validate() const {
  const std::pair<const char*, std::string> parts[] = {{"tags", tags.validate()},
                                                       {"localizer", localizer.validate()},
                                                       {"cuboids", cuboids.validate()},
                                                       {"graspability", graspability.validate()},
                                                       {"grasp_union", grasp_union.validate()},
                                                       {"targets", targets.validate()}};
  for (const auto& [name, why] : parts)
    if (!why.empty()) return std::string(name) + "." + why;
  if (!(box_merge_distance > 0)) return "box_merge_distance: expected a positive number of metres";
  if (!(pile_above_rim >= 0 && pile_above_rim <= 1))
    return "pile_above_rim: expected a height in [0, 1] m, got " + std::to_string(pile_above_rim);
  if (!(bin_slack >= 0 && bin_slack <= 0.2))
    return "bin_slack: expected a distance in [0, 0.2] m, got " + std::to_string(bin_slack);
  if (threads < 0) return "threads: expected >= 0 (0: all hardware threads), got " +
                          std::to_string(threads);
  return {};
}

void markDroppedGrasps(TrayPerception& tray, const std::vector<std::string>& dropped_ids) {
  const std::set<std::string> gone(dropped_ids.begin(), dropped_ids.end());
  for (const GraspCaptureView& view : tray.grasp_views) {
    std::vector<bool> dropped;
    for (const std::string& id : view.group_ids) dropped.push_back(gone.count(id) > 0);
    if (view.overlay < tray.overlays.size())
      tray.overlays[view.overlay].second =
          drawGraspOverlay(view.depth, view.result, view.hand, view.roi, dropped);
  }
}

const char* toString(SessionPerception::Status status) {
  return status == SessionPerception::Status::kOk ? "ok" : "failed";
}

SessionPerception perceiveSession(const io::Session& session,
                                  const SessionPerceptionOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("perceiveSession: options: " + why);
  SessionPerception out;
  out.scenario = session.scenario;
  std::map<std::string, std::vector<grasp::GraspSet>> random_grasps;  // by tray id
  std::string failures;
  if (!options.ground_truth) {
    // Each recording's tray, checked first (in order, so that the error is the sequential one).
    std::vector<int> tray_of;
    std::set<int> distinct;
    for (const io::TrayRecording& rec : session.recordings) {
      const int t = out.scenario.trayIndex(rec.tray_id);
      if (t < 0)
        throw InputError::field(session.source, "recordings.tray", "a tray id of the scenario",
                                "\"" + rec.tray_id + "\"");
      tray_of.push_back(t);
      distinct.insert(t);
      random_grasps[out.scenario.trays[t].id];  // every entry exists before the threads start
    }
    // One recording per work item; the trays are distinct (or everything runs on one thread), so
    // no two items write the same tray.
    const int items = static_cast<int>(tray_of.size());
    int threads = options.threads > 0 ? options.threads
                                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (static_cast<int>(distinct.size()) != items) threads = 1;
    threads = std::max(1, std::min(threads, items));
    std::vector<TrayPerception> results(items);
    std::vector<std::exception_ptr> errors(items);
    std::atomic<int> next{0};
    const auto worker = [&]() {
      const TagDetector detector(options.tags);
      IntrinsicsCache intrinsics;
      for (int i = next++; i < items; i = next++) {
        try {
          const io::TrayRecording& rec = session.recordings[i];
          scene::Tray& tray = out.scenario.trays[tray_of[i]];
          TrayPerception& tp = results[i];
          tp.tray_id = tray.id;
          tp.placement = rec.placement;
          if (rec.pose_stated) {  // no tag in view: the session states the tray's pose
            tp.pose_stated = true;
            tp.X_MapTray = rec.X_MapTray;
            tp.correction_m = (tp.X_MapTray.translation() - tray.X_MapTray.translation()).norm();
            tp.correction_rad = rotationDistance(tp.X_MapTray.linear(), tray.X_MapTray.linear());
            tp.ok = true;
          } else {
            tp.ok = localiseTray(tray, rec, options, detector, intrinsics, tp);
          }
          if (tp.ok) {
            tray.X_MapTray = tp.X_MapTray;
            tp.ok = rec.placement == io::Placement::kRegular
                        ? perceiveRegular(tray, rec, options, intrinsics, tp)
                        : perceiveRandom(tray, rec, session.graspability, options, intrinsics, tp,
                                         random_grasps[tray.id]);
          }
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    for (int i = 0; i < items; ++i) {
      if (errors[i]) std::rethrow_exception(errors[i]);
      if (!results[i].ok) failures += (failures.empty() ? "" : "; ") + results[i].message;
      out.trays.push_back(std::move(results[i]));
    }
  }
  // Grasps per global object: model-based for boxes, the groups' own for random bins.
  out.grasps = scene::modelBasedGrasps(out.scenario);
  for (int t = 0; t < static_cast<int>(out.scenario.trays.size()); ++t) {
    const auto it = random_grasps.find(out.scenario.trays[t].id);
    if (it == random_grasps.end()) continue;
    for (int o = 0; o < static_cast<int>(it->second.size()); ++o)
      out.grasps[out.scenario.globalObjectIndex(t, o)] = it->second[o];
  }
  if (!failures.empty()) {
    out.status = SessionPerception::Status::kFailed;
    out.message = failures;
  } else if (const std::string why = out.scenario.validate(); !why.empty()) {
    out.status = SessionPerception::Status::kFailed;
    out.message = "the perceived scene is inconsistent: " + why;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace baseplan::session
