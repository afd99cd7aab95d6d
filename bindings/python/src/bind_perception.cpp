// Bindings of perception/: depth I/O and back-projection, the synthetic renderer, cuboid fitting,
// graspability, bin interior, AprilTag detection / pose / rendering, tray localisation, OctoMap.
//
// Images: cv::Mat <-> numpy. Input arrays of dtype uint8, uint16, int32, float32 or float64 with
// shape (H, W) or (H, W, C) are wrapped without a copy when their rows are contiguous (a copy is
// made otherwise); the C++ functions check the type (depth: float32 [m], NaN invalid; grey: uint8).
// Output images share the cv::Mat's buffer (no copy): the numpy array keeps it alive.

#include "bindings.h"

#include <opencv2/core.hpp>

#include <map>
#include <memory>

#include "baseplan/perception/bin_interior.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/cuboid_fit.h"
#include "baseplan/perception/depth_image.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/depth_renderer.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/graspability_overlay.h"
#include "baseplan/perception/hand_model.h"
#include "baseplan/perception/library_messages.h"
#include "baseplan/perception/octomap_builder.h"
#include "baseplan/perception/plane_fit.h"
#include "baseplan/perception/point_cloud.h"
#include "baseplan/perception/render_scene.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_image_refine.h"
#include "baseplan/perception/tag_pose.h"
#include "baseplan/perception/tag_renderer.h"
#include "baseplan/perception/tray_localizer.h"

namespace pybind11::detail {

template <>
struct type_caster<cv::Mat> {
 public:
  PYBIND11_TYPE_CASTER(cv::Mat, const_name("numpy.ndarray"));

  bool load(handle src, bool convert) {
    if (!isinstance<array>(src)) return false;
    array a = reinterpret_borrow<array>(src);
    int depth;
    const auto kind = a.dtype().kind();
    const auto size = a.itemsize();
    if (kind == 'u' && size == 1)
      depth = CV_8U;
    else if (kind == 'b' && size == 1)
      depth = CV_8U;
    else if (kind == 'u' && size == 2)
      depth = CV_16U;
    else if (kind == 'i' && size == 2)
      depth = CV_16S;
    else if (kind == 'i' && size == 4)
      depth = CV_32S;
    else if (kind == 'f' && size == 4)
      depth = CV_32F;
    else if (kind == 'f' && size == 8)
      depth = CV_64F;
    else
      throw baseplan::InputError::field("<python>", "image dtype",
                                        "uint8, uint16, int16, int32, float32 or float64",
                                        std::string(str(a.dtype())));
    if (a.ndim() != 2 && a.ndim() != 3)
      throw baseplan::InputError::field("<python>", "image shape", "(H, W) or (H, W, C)",
                                        std::to_string(a.ndim()) + " dimensions");
    const int channels = a.ndim() == 3 ? static_cast<int>(a.shape(2)) : 1;
    if (channels < 1 || channels > 4)
      throw baseplan::InputError::field("<python>", "image channels", "1 to 4",
                                        std::to_string(channels));
    const bool rows_contiguous =
        a.strides(a.ndim() - 1) == size &&
        (a.ndim() == 2 || a.strides(1) == static_cast<ssize_t>(size) * channels) &&
        a.strides(0) > 0 && reinterpret_cast<std::uintptr_t>(a.data()) % size == 0;
    if (!rows_contiguous) {
      if (!convert) return false;
      a = reinterpret_steal<array>(PyArray_FromAny_Proxy(a));  // C-contiguous copy
    }
    ref_ = a;
    value = cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)),
                    CV_MAKETYPE(depth, channels), const_cast<void*>(a.data()),
                    static_cast<std::size_t>(a.strides(0)));
    return true;
  }

  static handle cast(const cv::Mat& m_in, return_value_policy, handle) {
    cv::Mat m = m_in;
    std::string format;
    switch (m.depth()) {
      case CV_8U:
        format = format_descriptor<std::uint8_t>::format();
        break;
      case CV_8S:
        format = format_descriptor<std::int8_t>::format();
        break;
      case CV_16U:
        format = format_descriptor<std::uint16_t>::format();
        break;
      case CV_16S:
        format = format_descriptor<std::int16_t>::format();
        break;
      case CV_32S:
        format = format_descriptor<std::int32_t>::format();
        break;
      case CV_32F:
        format = format_descriptor<float>::format();
        break;
      case CV_64F:
        format = format_descriptor<double>::format();
        break;
      default:
        throw std::runtime_error("cv::Mat depth not supported");
    }
    if (m.empty()) return array(dtype(format), std::vector<ssize_t>{0, 0}).release();
    // A Mat that does not own its buffer (a view of caller memory) is copied; an owned one is
    // shared through its reference count.
    if (m.u == nullptr || m.dims != 2) m = m.clone();
    auto* keep = new cv::Mat(m);
    capsule owner(keep, [](void* p) { delete static_cast<cv::Mat*>(p); });
    std::vector<ssize_t> shape{m.rows, m.cols};
    std::vector<ssize_t> strides{static_cast<ssize_t>(m.step[0]),
                                 static_cast<ssize_t>(m.elemSize())};
    if (m.channels() > 1) {
      shape.push_back(m.channels());
      strides.push_back(static_cast<ssize_t>(m.elemSize1()));
    }
    return array(dtype(format), shape, strides, m.data, owner).release();
  }

 private:
  static PyObject* PyArray_FromAny_Proxy(const array& a) {
    return module_::import("numpy").attr("ascontiguousarray")(a).release().ptr();
  }
  array ref_;  // keeps the wrapped numpy buffer alive while the call runs
};

}  // namespace pybind11::detail

namespace baseplan::python {

namespace {

using namespace perception;

py::array_t<float> pointsF(const std::vector<Eigen::Vector3f>& p) {
  py::array_t<float> a({static_cast<py::ssize_t>(p.size()), py::ssize_t{3}});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = p[i](j);
  return a;
}

void bindDepth(py::module_& m) {
  py::class_<CameraIntrinsics>(m, "CameraIntrinsics",
                               "Pinhole intrinsics; optical frame x right, y down, z forward.")
      .def(py::init<>())
      .def(py::init([](int w, int h, double fx, double fy, double cx, double cy) {
             return CameraIntrinsics{w, h, fx, fy, cx, cy};
           }),
           py::arg("width"), py::arg("height"), py::arg("fx"), py::arg("fy"), py::arg("cx"),
           py::arg("cy"))
      .def_readwrite("width", &CameraIntrinsics::width, "[px]")
      .def_readwrite("height", &CameraIntrinsics::height, "[px]")
      .def_readwrite("fx", &CameraIntrinsics::fx, "[px]")
      .def_readwrite("fy", &CameraIntrinsics::fy, "[px]")
      .def_readwrite("cx", &CameraIntrinsics::cx, "[px]")
      .def_readwrite("cy", &CameraIntrinsics::cy, "[px]")
      .def("validate", &CameraIntrinsics::validate, "Empty string when valid, else what is wrong.")
      .def("back_project", &CameraIntrinsics::backProject, py::arg("u"), py::arg("v"), py::arg("z"),
           "Camera-frame point [m] at depth z seen at pixel (u, v).")
      .def("project", &CameraIntrinsics::project, py::arg("p_C"), "Pixel (u, v) of a point.");
  m.def("load_camera_intrinsics", &loadCameraIntrinsics, py::arg("path"),
        "Reads camera_info-style YAML. Raises InputError naming the field.");

  py::class_<DepthLoadOptions>(m, "DepthLoadOptions",
                               "Options of load_depth: 16-bit scale [m/unit], valid range [m].")
      .def(py::init<>())
      .def_readwrite("scale", &DepthLoadOptions::scale, "metres per unit of 16-bit images")
      .def_readwrite("min_depth", &DepthLoadOptions::min_depth, "[m]")
      .def_readwrite("max_depth", &DepthLoadOptions::max_depth, "[m]");
  m.def("load_depth", py::overload_cast<const std::string&, const DepthLoadOptions&>(&loadDepth),
        py::arg("path"), py::arg("options") = DepthLoadOptions{},
        "Depth file (16-bit PNG/TIFF, float TIFF, .npy) as a float32 HxW array [m], NaN invalid.");
  m.def("read_npy_float32", &readNpyFloat32, py::arg("path"),
        "A .npy float32 (H, W) file as a float32 array, values unchanged.");
  m.def("save_depth_png16", &saveDepthPng16, py::arg("path"), py::arg("depth"),
        py::arg("scale") = 0.001, "Writes float32 depth [m] as 16-bit PNG in units of scale m.");
  m.def("count_valid_depth", &countValidDepth, py::arg("depth"), "Finite pixels of a depth image.");
  m.def(
      "check_depth_image",
      [](const cv::Mat& d, const CameraIntrinsics& k) { checkDepthImage(d, k, "<python>"); },
      py::arg("depth"), py::arg("intrinsics"),
      "Raises InputError unless depth is float32 of the intrinsics' size.");
  m.def(
      "back_project_depth",
      [](const cv::Mat& d, const CameraIntrinsics& k, const Eigen::Isometry3d& X) {
        auto p = backProjectDepth(d, k, X);
        return pointsF(p).reshape(
            {static_cast<py::ssize_t>(d.rows), static_cast<py::ssize_t>(d.cols), py::ssize_t{3}});
      },
      py::arg("depth"), py::arg("intrinsics"),
      py::arg("X_WorldCamera") = Eigen::Isometry3d::Identity(),
      "(H, W, 3) float32 points in World [m] (NaN where the depth is).");
  m.def(
      "back_project_valid_depth",
      [](const cv::Mat& d, const CameraIntrinsics& k, const Eigen::Isometry3d& X) {
        return pointsF(backProjectValidDepth(d, k, X));
      },
      py::arg("depth"), py::arg("intrinsics"),
      py::arg("X_WorldCamera") = Eigen::Isometry3d::Identity(),
      "(N, 3) float32 finite points in World [m], row-major pixel order.");
}

void bindRender(py::module_& m) {
  py::class_<RenderBox>(
      m, "RenderBox", "A solid box for the renderer: pose X_WorldBox (4x4), edge lengths [m], id.")
      .def(py::init<>())
      .def(py::init([](const Eigen::Isometry3d& X, const Eigen::Vector3d& s, int id) {
             return RenderBox{X, s, id};
           }),
           py::arg("X_WorldBox"), py::arg("size"), py::arg("id") = 0)
      .def_readwrite("X_WorldBox", &RenderBox::X_WorldBox, "4x4 box centre pose in World")
      .def_readwrite("size", &RenderBox::size, "[m]")
      .def_readwrite("id", &RenderBox::id, "identifier");
  py::class_<RenderCylinder>(
      m, "RenderCylinder",
      "A solid capped cylinder for the renderer (axis z of X_WorldCylinder) [m].")
      .def(py::init<>())
      .def_readwrite("X_WorldCylinder", &RenderCylinder::X_WorldCylinder,
                     "4x4 cylinder centre pose in World (axis z)")
      .def_readwrite("radius", &RenderCylinder::radius, "[m]")
      .def_readwrite("length", &RenderCylinder::length, "[m]")
      .def_readwrite("id", &RenderCylinder::id, "identifier");
  py::class_<RenderScene>(m, "RenderScene", "Boxes and cylinders in World for the renderer.")
      .def(py::init<>())
      .def_readwrite("boxes", &RenderScene::boxes, "boxes")
      .def_readwrite("cylinders", &RenderScene::cylinders, "cylinders");
  m.attr("NO_HIT_ID") = kNoHitId;
  m.attr("TABLE_ID") = kTableId;
  m.attr("TRAY_ID") = kTrayId;
  m.attr("FIRST_PART_ID") = kFirstPartId;
  py::class_<TrayGeometry>(
      m, "TrayGeometry",
      "An open tray for the renderer: outer size, wall and bottom thickness [m].")
      .def(py::init<>())
      .def_readwrite("outer_size", &TrayGeometry::outer_size, "[m]")
      .def_readwrite("wall_thickness", &TrayGeometry::wall_thickness, "[m]")
      .def_readwrite("bottom_thickness", &TrayGeometry::bottom_thickness, "[m]")
      .def("inner_size", &TrayGeometry::innerSize, "inner floor (x, y) [m]");
  m.def("add_tray", &addTray, py::arg("scene"), py::arg("X_WorldTray"),
        py::arg("tray") = TrayGeometry{}, py::arg("id") = kTrayId, "Adds a tray (5 boxes).");
  m.def("add_table", &addTable, py::arg("scene"), py::arg("X_WorldTableTop"),
        py::arg("size_xy") = Eigen::Vector2d(1.2, 0.8), py::arg("thickness") = 0.04,
        py::arg("id") = kTableId, "Adds a table slab (top face centre X_WorldTableTop) [m].");
  m.def("add_box_grid", &addBoxGrid, py::arg("scene"), py::arg("X_WorldTray"), py::arg("tray"),
        py::arg("rows"), py::arg("cols"), py::arg("box_size"), py::arg("gap") = 0.003,
        py::arg("yaw") = 0.0, py::arg("first_id") = kFirstPartId,
        "rows x cols boxes standing in the tray; returns their ids.");
  py::class_<PileOptions>(m, "PileOptions",
                          "Random pile of boxes and cylinders in a bin (sizes in m, seed).")
      .def(py::init<>())
      .def_readwrite("part_count", &PileOptions::part_count, "parts to drop")
      .def_readwrite("cylinder_fraction", &PileOptions::cylinder_fraction,
                     "probability a part is a cylinder")
      .def_readwrite("max_height", &PileOptions::max_height, "[m]")
      .def_readwrite("seed", &PileOptions::seed, "random seed (same seed, same result)")
      .def_readwrite("first_id", &PileOptions::first_id, "id of the first part");
  m.def("add_random_pile", &addRandomPile, py::arg("scene"), py::arg("X_WorldTray"),
        py::arg("tray") = TrayGeometry{}, py::arg("options") = PileOptions{},
        "Random pile of parts in the tray; returns the number placed.");

  py::class_<DepthRenderOptions>(m, "DepthRenderOptions",
                                 "Renderer noise [m], dropped pixels, range [m], seed.")
      .def(py::init<>())
      .def_readwrite("noise_sigma", &DepthRenderOptions::noise_sigma, "[m]")
      .def_readwrite("dropped_fraction", &DepthRenderOptions::dropped_fraction,
                     "fraction of hit pixels dropped, [0, 1)")
      .def_readwrite("min_range", &DepthRenderOptions::min_range, "[m]")
      .def_readwrite("max_range", &DepthRenderOptions::max_range, "[m]")
      .def_readwrite("seed", &DepthRenderOptions::seed, "random seed (same seed, same result)");
  py::class_<DepthRender>(m, "DepthRender",
                          "A synthetic depth image (float32 [m]), id image and ground truth.")
      .def_readonly("depth", &DepthRender::depth, "float32 HxW [m], NaN = no hit")
      .def_readonly("ids", &DepthRender::ids, "int32 HxW primitive ids")
      .def_readonly("true_depth", &DepthRender::true_depth, "noiseless float32 [m]")
      .def_readonly("scene", &DepthRender::scene, "primitives rendered (ground truth)")
      .def_readonly("X_WorldCamera", &DepthRender::X_WorldCamera,
                    "4x4 camera optical frame in World")
      .def_readonly("hit_pixels", &DepthRender::hit_pixels, "pixels that hit a primitive")
      .def_readonly("dropped_pixels", &DepthRender::dropped_pixels, "hit pixels set to NaN");
  m.def("render_depth", &renderDepth, py::arg("scene"), py::arg("intrinsics"),
        py::arg("X_WorldCamera"), py::arg("options") = DepthRenderOptions{},
        py::call_guard<py::gil_scoped_release>(),
        "Ray-cast depth image of the scene seen from X_WorldCamera (optical frame).");
  m.def("look_at", &lookAt, py::arg("eye"), py::arg("target"),
        py::arg("up") = Eigen::Vector3d::UnitZ(),
        "Camera pose (optical frame) at eye looking at target, image up near `up`.");
}

void bindCuboids(py::module_& m) {
  py::class_<PlaneFitOptions>(m, "PlaneFitOptions",
                              "RANSAC plane fit options (threshold [m], axis constraint [rad]).")
      .def(py::init<>())
      .def_readwrite("distance_threshold", &PlaneFitOptions::distance_threshold, "[m]")
      .def_readwrite("max_iterations", &PlaneFitOptions::max_iterations, "iteration cap")
      .def_readwrite("refine", &PlaneFitOptions::refine, "refine with Ceres")
      .def_readwrite("axis", &PlaneFitOptions::axis, "unit axis")
      .def_readwrite("max_axis_angle", &PlaneFitOptions::max_axis_angle, "[rad]")
      .def_readwrite("viewpoint", &PlaneFitOptions::viewpoint, "normal points to this side");
  py::class_<PlaneFitResult>(m, "PlaneFitResult",
                             "The plane a x + b y + c z + d = 0 (unit normal) and its inliers.")
      .def_readonly("found", &PlaneFitResult::found, "a solution was found")
      .def_readonly("coefficients", &PlaneFitResult::coefficients, "(a, b, c, d), unit normal")
      .def_readonly("inliers", &PlaneFitResult::inliers, "indices of the inlier points")
      .def_readonly("message", &PlaneFitResult::message, "why (empty when OK)");
  m.def(
      "fit_plane",
      [](const py::object& pts, const PlaneFitOptions& o) {
        const auto p = arrayPoints<3>(pts);
        std::vector<Eigen::Vector3f> f(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) f[i] = p[i].cast<float>();
        py::gil_scoped_release release;
        return fitPlane(f, o);
      },
      py::arg("points"), py::arg("options") = PlaneFitOptions{},
      "Dominant plane of (N, 3) points by RANSAC (PCL), NaN points skipped.");
  m.def("silence_library_messages", &silenceLibraryMessages,
        "Turns off PCL's own console messages for the whole process (e.g. one 'Sample points too "
        "similar or collinear!' line per RANSAC sample on collinear points); fit_plane's result "
        "reports the same failure. See library_messages.h.");

  py::class_<CuboidFitOptions>(m, "CuboidFitOptions", "Options of fit_cuboids (see cuboid_fit.h).")
      .def(py::init<>())
      .def_readwrite("crop_margin", &CuboidFitOptions::crop_margin, "[m]")
      .def_readwrite("max_height", &CuboidFitOptions::max_height, "[m]")
      .def_readwrite("min_object_height", &CuboidFitOptions::min_object_height, "[m]")
      .def_readwrite("edge_height_step", &CuboidFitOptions::edge_height_step, "[m]")
      .def_readwrite("min_segment_pixels", &CuboidFitOptions::min_segment_pixels,
                     "smaller segments are ignored")
      .def_readwrite("min_top_fraction", &CuboidFitOptions::min_top_fraction,
                     "least share of a segment's flat pixels at its top height (fewer: a slope, "
                     "refused)")
      .def_readwrite("refine", &CuboidFitOptions::refine, "refine with Ceres")
      .def("validate", &CuboidFitOptions::validate, "Empty string when valid, else what is wrong.");
  py::class_<FittedCuboid>(m, "FittedCuboid", "A fitted box in the tray frame.")
      .def_readonly("X_TrayBox", &FittedCuboid::X_TrayBox, "4x4 box centre pose")
      .def_readonly("size", &FittedCuboid::size, "length >= width, height [m]")
      .def_readonly("point_count", &FittedCuboid::point_count, "points of the segment")
      .def_readonly("top_point_count", &FittedCuboid::top_point_count, "points on the top face")
      .def_readonly("rms_residual", &FittedCuboid::rms_residual, "[m]");
  py::enum_<CuboidFitStatus>(m, "CuboidFitStatus")
      .value("OK", CuboidFitStatus::kOk)
      .value("NO_POINTS", CuboidFitStatus::kNoPoints)
      .value("NO_OBJECTS", CuboidFitStatus::kNoObjects);
  py::class_<CuboidFitResult>(m, "CuboidFitResult",
                              "Fitted boxes (tray frame), floor plane and point counts.")
      .def_readonly("status", &CuboidFitResult::status, "status enum")
      .def_readonly("message", &CuboidFitResult::message, "why (empty when OK)")
      .def_readonly("cuboids", &CuboidFitResult::cuboids, "sorted by centre x, then y")
      .def_readonly("floor_plane_Tray", &CuboidFitResult::floor_plane_Tray,
                    "floor (a, b, c, d) in the tray frame, normal up")
      .def_readonly("floor_fitted", &CuboidFitResult::floor_fitted,
                    "False: too few floor points, z = 0 assumed")
      .def_readonly("cropped_points", &CuboidFitResult::cropped_points,
                    "valid points inside the crop")
      .def_readonly("floor_inliers", &CuboidFitResult::floor_inliers, "floor RANSAC inliers")
      .def_readonly("object_points", &CuboidFitResult::object_points, "points above the floor")
      .def_readonly("segment_count", &CuboidFitResult::segment_count,
                    "segments before the size filter")
      .def_readonly("sloped_segments", &CuboidFitResult::sloped_segments,
                    "segments refused as slopes (min_top_fraction)");
  m.def("fit_cuboids", &fitCuboids, py::arg("depth"), py::arg("intrinsics"),
        py::arg("X_TrayCamera"), py::arg("tray_inner_size"),
        py::arg("options") = CuboidFitOptions{}, py::call_guard<py::gil_scoped_release>(),
        "Boxes standing on a tray floor from one float32 depth image [m]; poses in the tray "
        "frame.");
}

void bindGraspability(py::module_& m) {
  py::class_<HandModel>(m, "HandModel", "Two-finger hand for graspability [m].")
      .def(py::init<>())
      .def_readwrite("opening_width", &HandModel::opening_width, "[m]")
      .def_readwrite("finger_width", &HandModel::finger_width, "[m]")
      .def_readwrite("finger_thickness", &HandModel::finger_thickness, "[m]")
      .def_readwrite("insertion_depth", &HandModel::insertion_depth, "[m]")
      .def("validate", &HandModel::validate, "Empty string when valid, else what is wrong.");
  py::class_<GraspabilityOptions> go(m, "GraspabilityOptions",
                                     "Options of evaluate_graspability (Domae et al. 2014).");
  py::enum_<GraspabilityOptions::Method>(go, "Method", "Algorithm.")
      .value("MIN_FILTER", GraspabilityOptions::Method::MinFilter)
      .value("FILTER_2D", GraspabilityOptions::Method::Filter2D);
  go.def(py::init<>())
      .def_readwrite("hand", &GraspabilityOptions::hand, "hand model")
      .def_readwrite("num_rotations", &GraspabilityOptions::num_rotations,
                     "hand rotations over 180 deg")
      .def_readwrite("theta_offset", &GraspabilityOptions::theta_offset, "[rad]")
      .def_readwrite("num_levels", &GraspabilityOptions::num_levels,
                     "depth levels from the top down")
      .def_readwrite("level_step", &GraspabilityOptions::level_step, "[m]")
      .def_readwrite("top_quantile", &GraspabilityOptions::top_quantile,
                     "z_top quantile of valid depths")
      .def_readwrite("working_depth", &GraspabilityOptions::working_depth, "[m]; 0: median")
      .def_readwrite("smoothing_sigma", &GraspabilityOptions::smoothing_sigma, "[m]")
      .def_readwrite("nms_radius", &GraspabilityOptions::nms_radius, "[m]")
      .def_readwrite("min_score", &GraspabilityOptions::min_score,
                     "smallest smoothed graspability kept")
      .def_readwrite("max_grasps", &GraspabilityOptions::max_grasps, "0: all")
      .def_readwrite("invalid_is_obstacle", &GraspabilityOptions::invalid_is_obstacle,
                     "invalid pixels count as obstacles")
      .def_property(
          "roi_mask", [](const GraspabilityOptions& o) { return o.roi_mask; },
          [](GraspabilityOptions& o, const cv::Mat& mask) { o.roi_mask = mask.clone(); },
          "uint8 HxW mask of allowed grasp centres (copied); empty array: everywhere")
      .def_property(
          "roi_rect",
          [](const GraspabilityOptions& o) {
            return std::array<int, 4>{o.roi_rect.x, o.roi_rect.y, o.roi_rect.width,
                                      o.roi_rect.height};
          },
          [](GraspabilityOptions& o, const std::array<int, 4>& r) {
            o.roi_rect = cv::Rect(r[0], r[1], r[2], r[3]);
          },
          "(x, y, width, height) [px], used when roi_mask is empty")
      .def_readwrite("method", &GraspabilityOptions::method, "algorithm choice")
      .def("validate", &GraspabilityOptions::validate,
           "Empty string when valid, else what is wrong.");
  py::class_<ImageGrasp>(m, "ImageGrasp", "A grasp in image and camera terms.")
      .def(py::init<>())
      .def_readwrite("u", &ImageGrasp::u, "[px]")
      .def_readwrite("v", &ImageGrasp::v, "[px]")
      .def_readwrite("theta", &ImageGrasp::theta, "[rad]")
      .def_readwrite("level", &ImageGrasp::level, "depth level index")
      .def_readwrite("cut_depth", &ImageGrasp::cut_depth, "[m]")
      .def_readwrite("score", &ImageGrasp::score, "quality, higher is better")
      .def_readwrite("X_CameraGrasp", &ImageGrasp::X_CameraGrasp, "4x4 in the optical frame")
      .def_readwrite("opening_width", &ImageGrasp::opening_width, "[m]");
  py::class_<GraspabilityResult> gr(
      m, "GraspabilityResult",
      "Grasps (best first, camera optical frame) and the evaluation scales.");
  py::enum_<GraspabilityResult::Status>(gr, "Status", "Status of the result.")
      .value("OK", GraspabilityResult::Status::Ok)
      .value("NO_VALID_DEPTH", GraspabilityResult::Status::NoValidDepth)
      .value("NO_GRASP", GraspabilityResult::Status::NoGrasp);
  gr.def_readonly("status", &GraspabilityResult::status, "status enum")
      .def_readonly("message", &GraspabilityResult::message, "why (empty when OK)")
      .def_readonly("grasps", &GraspabilityResult::grasps, "best first")
      .def_readonly("z_top", &GraspabilityResult::z_top, "[m]")
      .def_readonly("working_depth", &GraspabilityResult::working_depth, "[m]")
      .def_readonly("px_per_m", &GraspabilityResult::px_per_m, "mask scale [px/m]")
      .def_readonly("cut_depths", &GraspabilityResult::cut_depths, "[m]")
      .def_readonly("thetas", &GraspabilityResult::thetas, "[rad]")
      .def_readonly("graspable", &GraspabilityResult::graspable,
                    "uint8 maps, index rotation * num_levels + level (keep_maps=True)");
  m.def("evaluate_graspability", &evaluateGraspability, py::arg("depth"), py::arg("intrinsics"),
        py::arg("options") = GraspabilityOptions{}, py::arg("keep_maps") = false,
        py::call_guard<py::gil_scoped_release>(),
        "Graspability grasps on a float32 depth image [m]; grasps in the camera optical frame.");
  m.def("grasp_pose_in_camera", &graspPoseInCamera, py::arg("intrinsics"), py::arg("u"),
        py::arg("v"), py::arg("theta"), py::arg("z"),
        "4x4 gripper pose in the camera of a grasp at pixel (u, v), angle theta, depth z [m].");
  py::class_<GraspUnionOptions>(m, "GraspUnionOptions",
                                "Tolerances for merging grasps of several captures [m, rad].")
      .def(py::init<>())
      .def_readwrite("position_tolerance", &GraspUnionOptions::position_tolerance, "[m]")
      .def_readwrite("angle_tolerance", &GraspUnionOptions::angle_tolerance, "[rad]");
  py::class_<GraspCapture>(m, "GraspCapture", "A capture's grasps and X_TrayCamera.")
      .def(py::init<>())
      .def(py::init([](std::vector<ImageGrasp> g, const Eigen::Isometry3d& X) {
             return GraspCapture{std::move(g), X};
           }),
           py::arg("grasps"), py::arg("X_TrayCamera"))
      .def_readwrite("grasps", &GraspCapture::grasps, "grasps")
      .def_readwrite("X_TrayCamera", &GraspCapture::X_TrayCamera,
                     "4x4 camera optical frame in the tray frame");
  m.def("unite_grasp_sets", &uniteGraspSets, py::arg("captures"), py::arg("object_id"),
        py::arg("options") = GraspUnionOptions{},
        "Union of the captures' grasps in the tray frame as a grasp.GraspSet.");
  m.def("draw_graspability_overlay", &drawGraspabilityOverlay, py::arg("depth"), py::arg("result"),
        py::arg("hand"), py::arg("roi") = cv::Mat(),
        "uint8 HxWx3 BGR overlay of the grasps on the depth.");

  py::class_<BinInteriorOptions>(m, "BinInteriorOptions",
                                 "Options of find_bin_interior (heights and radii in m).")
      .def(py::init<>())
      .def_readwrite("margin", &BinInteriorOptions::margin, "[m]")
      .def_readwrite("floor_band", &BinInteriorOptions::floor_band, "[m]")
      .def_readwrite("object_height", &BinInteriorOptions::object_height, "[m]");
  py::class_<BinInterior> bi(m, "BinInterior",
                             "The bin interior found in a depth image (uint8 masks, heights [m]).");
  py::enum_<BinInterior::Status>(bi, "Status", "Status of the result.")
      .value("OK", BinInterior::Status::Ok)
      .value("NO_VALID_DEPTH", BinInterior::Status::NoValidDepth)
      .value("NO_FLOOR", BinInterior::Status::NoFloor);
  bi.def_readonly("status", &BinInterior::status, "status enum")
      .def_readonly("message", &BinInterior::message, "why (empty when OK)")
      .def_readonly("mask", &BinInterior::mask, "uint8, 255 inside")
      .def_readonly("objects", &BinInterior::objects, "uint8, 255 on objects")
      .def_readonly("rim", &BinInterior::rim, "uint8, 255 on the rim")
      .def_readonly("height", &BinInterior::height, "float32 heights [m]")
      .def_readonly("rim_height", &BinInterior::rim_height, "[m]")
      .def_readonly("floor_height", &BinInterior::floor_height, "[m]")
      .def_readonly("area", &BinInterior::area, "[px]");
  m.def("find_bin_interior", &findBinInterior, py::arg("depth"), py::arg("intrinsics"),
        py::arg("X_WorldCamera"), py::arg("options") = BinInteriorOptions{},
        "Bin interior from heights (World z up).");
}

void bindTags(py::module_& m) {
  py::class_<TagDetectorOptions>(m, "TagDetectorOptions",
                                 "AprilTag detector settings (apriltag 3.3 defaults).")
      .def(py::init<>())
      .def_readwrite("quad_decimate", &TagDetectorOptions::quad_decimate,
                     "decimation factor (>= 1)")
      .def_readwrite("quad_sigma", &TagDetectorOptions::quad_sigma, "[px]")
      .def_readwrite("refine_edges", &TagDetectorOptions::refine_edges,
                     "snap quad edges to gradients")
      .def_readwrite("decode_sharpening", &TagDetectorOptions::decode_sharpening,
                     "sharpening of decoded bits")
      .def_readwrite("threads", &TagDetectorOptions::threads, "worker threads (0: all cores)")
      .def_readwrite("max_hamming", &TagDetectorOptions::max_hamming, "bits corrected, 0..3")
      .def_static("reference", &TagDetectorOptions::reference);
  py::class_<TagDetection>(m, "TagDetection", "A tag36h11 detection; pixels x right, y down.")
      .def(py::init<>())
      .def_readwrite("id", &TagDetection::id, "identifier")
      .def_readwrite("hamming", &TagDetection::hamming, "bits corrected")
      .def_readwrite("decision_margin", &TagDetection::decision_margin, "decoding confidence")
      .def_property(
          "corners",
          [](const TagDetection& d) {
            return pointsArray<2>(std::vector<Eigen::Vector2d>(d.corners.begin(), d.corners.end()));
          },
          [](TagDetection& d, const py::object& c) {
            const auto p = arrayPoints<2>(c);
            if (p.size() != 4)
              throw InputError::field("<python>", "corners", "4 points", std::to_string(p.size()));
            for (int k = 0; k < 4; ++k) d.corners[k] = p[k];
          },
          "(4, 2) corners p0..p3 [px] (bottom-left, bottom-right, top-right, top-left)")
      .def_readwrite("centre", &TagDetection::centre, "[px]")
      .def_readwrite("H", &TagDetection::H, "tag (-1..1) to image homography");
  py::class_<TagDetector>(m, "TagDetector", "AprilTag tag36h11 detector (one per thread).")
      .def(py::init<const TagDetectorOptions&>(), py::arg("options") = TagDetectorOptions{})
      .def("detect", &TagDetector::detect, py::arg("image"),
           "Detections in a uint8 HxW grey image, sorted by id.");
  py::class_<TagImageRefineOptions>(m, "TagImageRefineOptions",
                                    "Refinement of a tag pose on the image's pixels.")
      .def(py::init<>())
      .def_readwrite("inner_margin", &TagImageRefineOptions::inner_margin,
                     "pixels used lie this far inside the white outer cell's edge [cells]")
      .def_readwrite("initial_blur", &TagImageRefineOptions::initial_blur, "[px]; fitted")
      .def_readwrite("huber_scale", &TagImageRefineOptions::huber_scale, "[grey levels]")
      .def_readwrite("max_iterations", &TagImageRefineOptions::max_iterations, "Ceres iterations")
      .def_readwrite("min_pixels", &TagImageRefineOptions::min_pixels, "fewer: not refined")
      .def_readwrite("max_pixels", &TagImageRefineOptions::max_pixels,
                     "a larger tag is sampled on a regular pixel grid to about this")
      .def_readwrite("max_corner_shift", &TagImageRefineOptions::max_corner_shift,
                     "larger corner moves are rejected [px]")
      .def_readwrite("min_contrast", &TagImageRefineOptions::min_contrast,
                     "lower fitted contrast is rejected [grey levels]");
  py::class_<TagImageRefinement> tir(m, "TagImageRefinement",
                                     "A tag pose refined on the image, with its fit.");
  py::enum_<TagImageRefinement::Status>(tir, "Status", "Status of the refinement.")
      .value("REFINED", TagImageRefinement::Status::Refined)
      .value("TOO_FEW_PIXELS", TagImageRefinement::Status::TooFewPixels)
      .value("NOT_CONVERGED", TagImageRefinement::Status::NotConverged)
      .value("MOVED_TOO_FAR", TagImageRefinement::Status::MovedTooFar)
      .value("LOW_CONTRAST", TagImageRefinement::Status::LowContrast);
  tir.def_readonly("status", &TagImageRefinement::status, "status enum")
      .def_readonly("message", &TagImageRefinement::message, "what was fitted, or why not")
      .def_readonly("X_CameraTag", &TagImageRefinement::X_CameraTag,
                    "4x4 refined pose (the initial one when not refined)")
      .def_readonly("pixels", &TagImageRefinement::pixels, "pixels compared")
      .def_readonly("rms_residual", &TagImageRefinement::rms_residual, "[grey levels]")
      .def_readonly("initial_rms_residual", &TagImageRefinement::initial_rms_residual,
                    "[grey levels]")
      .def_readonly("black", &TagImageRefinement::black, "fitted grey level")
      .def_readonly("white", &TagImageRefinement::white, "fitted grey level")
      .def_readonly("blur_px", &TagImageRefinement::blur_px, "fitted blur [px]")
      .def_readonly("max_corner_shift", &TagImageRefinement::max_corner_shift, "[px]")
      .def_property_readonly("ok", &TagImageRefinement::ok, "status is REFINED");
  m.def("refine_tag_pose_on_image", &refineTagPoseOnImage, py::arg("image"), py::arg("tag_id"),
        py::arg("tag_size"), py::arg("X_CameraTag_initial"), py::arg("intrinsics"),
        py::arg("options") = TagImageRefineOptions{},
        "Refines a tag pose on every pixel of the tag in a uint8 grey image.");
  py::class_<TagPoseOptions>(m, "TagPoseOptions",
                             "Tag edge [m], Ceres refinement of the IPPE pose, image refinement.")
      .def(py::init<>())
      .def_readwrite("tag_size", &TagPoseOptions::tag_size, "[m]")
      .def_readwrite("refine", &TagPoseOptions::refine, "refine with Ceres")
      .def_readwrite("max_iterations", &TagPoseOptions::max_iterations, "iteration cap")
      .def_readwrite("refine_on_image", &TagPoseOptions::refine_on_image,
                     "with an image: refine on its pixels")
      .def_readwrite("image_refine", &TagPoseOptions::image_refine, "TagImageRefineOptions");
  py::class_<TagPose>(
      m, "TagPose", "Pose of a detected tag in the camera optical frame, reprojection errors [px].")
      .def_readonly("id", &TagPose::id, "identifier")
      .def_readonly("X_CameraTag", &TagPose::X_CameraTag, "4x4, optical frame")
      .def_readonly("rms_reprojection_error", &TagPose::rms_reprojection_error, "[px]")
      .def_readonly("ippe_rms_reprojection_error", &TagPose::ippe_rms_reprojection_error, "[px]")
      .def_readonly("refined", &TagPose::refined, "refined with Ceres")
      .def_readonly("image_used", &TagPose::image_used, "refined on an image was tried")
      .def_readonly("image", &TagPose::image, "TagImageRefinement");
  m.def("tag_corner", &tagCorner, py::arg("k"), py::arg("size"),
        "Corner k of a tag of edge `size` in the tag frame [m].");
  m.def(
      "estimate_tag_pose",
      [](const TagDetection& d, const CameraIntrinsics& K, const TagPoseOptions& o,
         const py::object& image) {
        if (image.is_none()) return estimateTagPose(d, K, o);
        return estimateTagPose(d, K, o, image.cast<cv::Mat>());
      },
      py::arg("detection"), py::arg("intrinsics"), py::arg("options") = TagPoseOptions{},
      py::arg("image") = py::none(),
      "IPPE + Ceres pose of a detected tag; given its uint8 grey image, refined on its pixels.");

  py::class_<TagPlacement>(m, "TagPlacement",
                           "A tag to render: id, edge [m], X_CameraTag (4x4, optical frame).")
      .def(py::init<>())
      .def(py::init([](int id, double size, const Eigen::Isometry3d& X) {
             return TagPlacement{id, size, X};
           }),
           py::arg("id"), py::arg("size"), py::arg("X_CameraTag"))
      .def_readwrite("id", &TagPlacement::id, "identifier")
      .def_readwrite("size", &TagPlacement::size, "[m]")
      .def_readwrite("X_CameraTag", &TagPlacement::X_CameraTag,
                     "4x4 tag pose in the camera optical frame");
  py::class_<TagRenderOptions>(
      m, "TagRenderOptions",
      "Tag rendering: background, margin, supersampling, blur [px], noise, seed.")
      .def(py::init<>())
      .def_readwrite("background", &TagRenderOptions::background, "grey level 0..255")
      .def_readwrite("extra_white_cells", &TagRenderOptions::extra_white_cells,
                     "white margin beyond the library's [cells]")
      .def_readwrite("supersampling", &TagRenderOptions::supersampling,
                     "rendering resolution factor 1..8")
      .def_readwrite("blur_sigma", &TagRenderOptions::blur_sigma, "[px]")
      .def_readwrite("noise_sigma", &TagRenderOptions::noise_sigma, "Gaussian noise std")
      .def_readwrite("seed", &TagRenderOptions::seed, "random seed (same seed, same result)");
  py::class_<TagGroundTruth>(m, "TagGroundTruth",
                             "Ground truth of a rendered tag: pose and projected corners [px].")
      .def_readonly("id", &TagGroundTruth::id, "identifier")
      .def_readonly("size", &TagGroundTruth::size, "full edge lengths [m]")
      .def_readonly("X_CameraTag", &TagGroundTruth::X_CameraTag,
                    "4x4 tag pose in the camera optical frame")
      .def_property_readonly(
          "corners",
          [](const TagGroundTruth& g) {
            return pointsArray<2>(std::vector<Eigen::Vector2d>(g.corners.begin(), g.corners.end()));
          },
          "(4, 2) projected corners [px], TagDetection order");
  py::class_<TagRender>(m, "TagRender", "A rendered uint8 grey image and the tags' ground truth.")
      .def_readonly("image", &TagRender::image, "uint8 HxW")
      .def_readonly("tags", &TagRender::tags, "ground truth per tag");
  m.def("render_tags", &renderTags, py::arg("tags"), py::arg("intrinsics"),
        py::arg("options") = TagRenderOptions{}, "Synthetic grey image of tag36h11 markers.");

  py::class_<TrayTag>(m, "TrayTag", "A tag fixed to a tray: edge [m] and X_TagTray (4x4).")
      .def(py::init<>())
      .def(py::init([](double size, const Eigen::Isometry3d& X) {
             return TrayTag{size, X};
           }),
           py::arg("size"), py::arg("X_TagTray"))
      .def_readwrite("size", &TrayTag::size, "[m]")
      .def_readwrite("X_TagTray", &TrayTag::X_TagTray, "tray pose in the tag frame");
  py::class_<TrayLocalizerOptions>(m, "TrayLocalizerOptions", "Ceres refinement of the tag poses.")
      .def(py::init<>())
      .def_readwrite("refine", &TrayLocalizerOptions::refine, "refine with Ceres")
      .def_readwrite("max_iterations", &TrayLocalizerOptions::max_iterations, "iteration cap")
      .def_readwrite("refine_on_image", &TrayLocalizerOptions::refine_on_image,
                     "refine each tag pose on the image when localize() has it")
      .def_readwrite("image_refine", &TrayLocalizerOptions::image_refine, "TagImageRefineOptions");
  py::class_<TrayLocalization> tl(m, "TrayLocalization",
                                  "The tray pose in camera, base and map frames from its tags.");
  py::enum_<TrayLocalization::Status>(tl, "Status", "Status of the result.")
      .value("OK", TrayLocalization::Status::Ok)
      .value("NO_TAG_FOUND", TrayLocalization::Status::NoTagFound)
      .value("UNKNOWN_TAG_ID", TrayLocalization::Status::UnknownTagId)
      .value("NO_USABLE_POSE", TrayLocalization::Status::NoUsablePose);
  tl.def_readonly("status", &TrayLocalization::status, "status enum")
      .def_readonly("message", &TrayLocalization::message, "why (empty when OK)")
      .def_readonly("X_CameraTray", &TrayLocalization::X_CameraTray,
                    "4x4 tray pose in the camera optical frame")
      .def_readonly("X_BaseTray", &TrayLocalization::X_BaseTray, "4x4 tray pose in base_link")
      .def_readonly("X_MapTray", &TrayLocalization::X_MapTray, "4x4 tray pose in Map")
      .def_readonly("tag_poses", &TrayLocalization::tag_poses, "poses of the tags used")
      .def_readonly("unknown_ids", &TrayLocalization::unknown_ids, "detected ids not this tray's")
      .def_readonly("unusable_ids", &TrayLocalization::unusable_ids,
                    "this tray's detected ids that gave no pose (skipped)")
      .def_readonly("max_position_spread", &TrayLocalization::max_position_spread, "[m]")
      .def_readonly("max_angle_spread", &TrayLocalization::max_angle_spread, "[rad]")
      .def_property_readonly("ok", &TrayLocalization::ok, "status is OK");
  py::class_<TrayLocalizer>(m, "TrayLocalizer", "Tray pose from its AprilTags.")
      .def(py::init<std::map<int, TrayTag>, const TrayLocalizerOptions&>(), py::arg("tags"),
           py::arg("options") = TrayLocalizerOptions{})
      .def(
          "localize",
          [](const TrayLocalizer& l, const std::vector<TagDetection>& d, const CameraIntrinsics& K,
             const Eigen::Isometry3d& X_BaseCamera, const Eigen::Isometry3d& X_MapBase,
             const py::object& image) {
            return l.localize(d, K, X_BaseCamera, X_MapBase,
                              image.is_none() ? cv::Mat() : image.cast<cv::Mat>());
          },
          py::arg("detections"), py::arg("intrinsics"), py::arg("X_BaseCamera"),
          py::arg("X_MapBase") = Eigen::Isometry3d::Identity(), py::arg("image") = py::none(),
          "X_CameraTray, X_BaseTray, X_MapTray from the tray's detected tags (each tag pose also "
          "refined on `image`, the uint8 grey image, when given).");
  m.def("average_rotations", &averageRotations, py::arg("rotations"),
        "Chordal L2 mean of 3x3 rotations.");
}

void bindOctoMap(py::module_& m) {
  py::class_<OctoMapOptions>(m, "OctoMapOptions",
                             "OctoMap resolution [m], range [m], pixel stride, sensor model.")
      .def(py::init<>())
      .def_readwrite("resolution", &OctoMapOptions::resolution, "[m]")
      .def_readwrite("max_range", &OctoMapOptions::max_range, "[m]; <= 0: none")
      .def_readwrite("pixel_stride", &OctoMapOptions::pixel_stride, "use every n-th pixel")
      .def_readwrite("prob_hit", &OctoMapOptions::prob_hit, "octomap hit probability")
      .def_readwrite("prob_miss", &OctoMapOptions::prob_miss, "octomap miss probability");
  py::class_<OctoMapBuilder>(m, "OctoMapBuilder", "OctoMap from depth frames (World frame).")
      .def(py::init<const OctoMapOptions&>(), py::arg("options") = OctoMapOptions{})
      .def("insert_depth", &OctoMapBuilder::insertDepth, py::arg("depth"), py::arg("intrinsics"),
           py::arg("X_WorldCamera"), py::call_guard<py::gil_scoped_release>(),
           "Inserts a float32 depth frame; returns the rays inserted.")
      .def_property_readonly("frame_count", &OctoMapBuilder::frameCount, "frames inserted")
      .def(
          "leaf_count", [](const OctoMapBuilder& b) { return b.tree().getNumLeafNodes(); },
          "Leaves of the tree.")
      .def(
          "is_occupied",
          [](const OctoMapBuilder& b, const Eigen::Vector3d& p) {
            const auto* n = b.tree().search(p.x(), p.y(), p.z());
            return n != nullptr && b.tree().isNodeOccupied(n);
          },
          py::arg("p_World"), "Whether the leaf at a World point [m] is known and occupied.")
      .def(
          "is_known",
          [](const OctoMapBuilder& b, const Eigen::Vector3d& p) {
            return b.tree().search(p.x(), p.y(), p.z()) != nullptr;
          },
          py::arg("p_World"), "Whether the leaf at a World point [m] is known (observed).")
      .def(
          "save",
          [](const OctoMapBuilder& b, const std::string& path) { saveOcTree(b.tree(), path); },
          py::arg("path"), "Writes a binary .bt file.");
  m.def(
      "octree_leaf_count",
      [](const std::string& path) { return loadOcTree(path)->getNumLeafNodes(); }, py::arg("path"),
      "Leaves of a .bt file (raises InputError when unreadable).");
}

}  // namespace

void bindPerception(py::module_& m) {
  bindDepth(m);
  bindRender(m);
  bindCuboids(m);
  bindGraspability(m);
  bindTags(m);
  bindOctoMap(m);
}

}  // namespace baseplan::python
