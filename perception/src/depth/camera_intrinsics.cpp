#include "baseplan/perception/camera_intrinsics.h"

#include <cmath>

namespace baseplan::perception {

std::string CameraIntrinsics::validate() const {
  if (width <= 0 || height <= 0)
    return "width and height: expected positive, got " + std::to_string(width) + " x " +
           std::to_string(height);
  if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy))
    return "fx, fy: expected positive focal lengths, got " + std::to_string(fx) + ", " +
           std::to_string(fy);
  if (!std::isfinite(cx) || !std::isfinite(cy)) return "cx, cy: expected finite numbers";
  return {};
}

}  // namespace baseplan::perception

// ---- loading from YAML ------------------------------------------------------------------------

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "baseplan/common/error.h"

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
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError::field(path, field, "a number", describe(n));
  }
}

int positiveInt(const YAML::Node& root, const std::string& key, const std::string& alt,
                const std::string& path) {
  const std::string field = root[key] ? key : (root[alt] ? alt : key + " (or " + alt + ")");
  const YAML::Node n = root[key] ? root[key] : root[alt];
  int value = 0;
  try {
    if (!n || !n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    value = n.as<int>();
  } catch (const YAML::Exception&) {
    throw InputError::field(path, field, "a positive integer", describe(n));
  }
  if (value <= 0) throw InputError::field(path, field, "a positive integer", std::to_string(value));
  return value;
}

}  // namespace

CameraIntrinsics loadCameraIntrinsics(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError::field(path, "file", "an existing camera_info YAML file", "no such file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError::field(path, "file", "valid YAML", std::string("a parse error: ") + e.what());
  }
  if (!root.IsMap())
    throw InputError::field(path, "document", "a map of camera_info keys", describe(root));
  CameraIntrinsics K;
  K.width = positiveInt(root, "width", "image_width", path);
  K.height = positiveInt(root, "height", "image_height", path);
  YAML::Node matrix;
  std::string matrix_field;
  if (root["K"]) {
    matrix = root["K"];
    matrix_field = "K";
  } else if (root["k"]) {
    matrix = root["k"];
    matrix_field = "k";
  } else if (root["camera_matrix"]) {
    matrix = root["camera_matrix"]["data"];
    matrix_field = "camera_matrix.data";
  }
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
  return K;
}

}  // namespace baseplan::perception
