#include "baseplan/perception/camera_intrinsics.h"

#include <cmath>
#include <initializer_list>

#include "baseplan/common/format.h"

namespace baseplan::perception {

std::string CameraIntrinsics::validate() const {
  if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
    return "width and height: expected 1 to " + std::to_string(kMaxImageSide) + " px, got " +
           std::to_string(width) + " x " + std::to_string(height);
  if (static_cast<long long>(width) * height > kMaxImagePixels)
    return "width and height: expected at most " + std::to_string(kMaxImagePixels) +
           " pixels, got " + std::to_string(width) + " x " + std::to_string(height);
  if (!(fx >= kMinFocalLength) || !(fy >= kMinFocalLength) || !(fx <= kMaxFocalLength) ||
      !(fy <= kMaxFocalLength))
    return "fx, fy: expected focal lengths from " + significant(kMinFocalLength) + " to " +
           significant(kMaxFocalLength) + " px, got " + significant(fx) + ", " + significant(fy);
  if (!(cx >= 0 && cx <= width) || !(cy >= 0 && cy <= height))
    return "cx, cy: expected the principal point inside the image (0 <= cx <= " +
           std::to_string(width) + ", 0 <= cy <= " + std::to_string(height) + "), got " +
           std::to_string(cx) + ", " + std::to_string(cy);
  return {};
}

}  // namespace baseplan::perception

// ---- loading from YAML ------------------------------------------------------------------------

#include <yaml-cpp/yaml.h>

#include "../../../core/src/common/yaml_reader.h"
#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"

namespace baseplan::perception {

namespace {

std::string describe(const YAML::Node& n) {
  if (!n) return "nothing (key missing)";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size()) + " items";
  if (n.IsMap()) return "a map";
  return "null";
}

double number(const YAML::Node& n, const std::string& path, const std::string& field) {
  if (!n || !n.IsScalar()) throw InputError::field(path, field, "a number", describe(n));
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError::field(path, field, "a number", describe(n));
  }
  if (!std::isfinite(v)) throw InputError::field(path, field, "a finite number", describe(n));
  return v;
}

// The list a camera file gives under the first present of `keys` (ROS 2: k, d; ROS 1: K, D), or
// as the `data` of the map `map_key` (OpenCV's and camera_calibration's layout): the node, and its
// field name in `field` ("" when the file has none of them; the node is then undefined). Nodes are
// copied, never assigned: assigning a missing key's node throws YAML::InvalidNode.
YAML::Node listField(const YAML::Node& root, std::initializer_list<const char*> keys,
                     const char* map_key, const char* map_expected, const std::string& path,
                     std::string& field) {
  for (const char* key : keys)
    if (root[key]) {
      field = key;
      return root[key];
    }
  field.clear();
  if (!root[map_key]) return YAML::Node();
  const YAML::Node map = root[map_key];
  if (!map.IsMap()) throw InputError::field(path, map_key, map_expected, describe(map));
  field = std::string(map_key) + ".data";
  return map["data"];
}

// The distortion coefficients, when the file has them, must all be 0 (the model is a pinhole).
void refuseDistortion(const YAML::Node& root, const std::string& path) {
  std::string field;
  const YAML::Node d = listField(root, {"D", "d"}, "distortion_coefficients",
                                 "a map with data: [numbers]", path, field);
  if (field.empty()) return;
  if (!d || !d.IsSequence()) throw InputError::field(path, field, "a list of numbers", describe(d));
  const std::string model =
      root["distortion_model"] && root["distortion_model"].IsScalar()
          ? " (distortion_model " + root["distortion_model"].Scalar() + ")"
          : "";
  for (std::size_t i = 0; i < d.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    if (number(d[i], path, at) != 0)
      throw InputError::field(
          path, at,
          "0: baseplan's camera model is a pinhole without lens distortion" + model +
              "; undistort the images first (cv::undistort, ROS image_proc) and give the "
              "rectified camera's matrix with zero coefficients",
          describe(d[i]));
  }
}

int positiveInt(const YAML::Node& root, const std::string& key, const std::string& alt,
                const std::string& path) {
  const std::string field = root[key] ? key : (root[alt] ? alt : key + " (or " + alt + ")");
  const YAML::Node n = root[key] ? root[key] : root[alt];
  if (root[key] && root[alt])
    throw InputError::field(path, key, "one of " + key + " and " + alt, "both");
  int value = 0;
  try {
    if (!n || !n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    value = n.as<int>();
  } catch (const YAML::Exception&) {
    throw InputError::field(path, field, "a positive integer", describe(n));
  }
  if (value <= 0 || value > kMaxImageSide)
    throw InputError::field(path, field,
                            "a positive integer of at most " + std::to_string(kMaxImageSide),
                            std::to_string(value));
  return value;
}

}  // namespace

CameraIntrinsics loadCameraIntrinsics(const std::string& path) {
  return parseCameraIntrinsics(readRegularFile(path, "camera_info YAML file", kMaxTextFileBytes),
                               path);
}

CameraIntrinsics parseCameraIntrinsics(const std::string& yaml, const std::string& path) {
  const YAML::Node root = detail::parseStrictYaml(yaml, path);
  if (!root.IsMap())
    throw InputError::field(path, "document", "a map of camera_info keys", describe(root));
  CameraIntrinsics K;
  K.width = positiveInt(root, "width", "image_width", path);
  K.height = positiveInt(root, "height", "image_height", path);
  std::string matrix_field;
  const YAML::Node matrix = listField(root, {"K", "k"}, "camera_matrix",
                                      "a map with data: [9 numbers]", path, matrix_field);
  if (!matrix_field.empty()) {
    if (!matrix || !matrix.IsSequence() || matrix.size() != 9)
      throw InputError::field(path, matrix_field, "a list of 9 numbers (row-major 3x3)",
                              describe(matrix));
    double k[9];
    for (int i = 0; i < 9; ++i)
      k[i] = number(matrix[i], path, matrix_field + "[" + std::to_string(i) + "]");
    K.fx = k[0];
    K.cx = k[2];
    K.fy = k[4];
    K.cy = k[5];
  } else if (root["fx"] || root["fy"] || root["cx"] || root["cy"]) {
    K.fx = number(root["fx"], path, "fx");
    K.fy = number(root["fy"], path, "fy");
    K.cx = number(root["cx"], path, "cx");
    K.cy = number(root["cy"], path, "cy");
  } else {
    throw InputError::field(path, "K", "K, camera_matrix.data or fx/fy/cx/cy", "none of them");
  }
  if (auto e = K.validate(); !e.empty()) throw InputError(path + ": " + e);
  refuseDistortion(root, path);
  return K;
}

}  // namespace baseplan::perception
