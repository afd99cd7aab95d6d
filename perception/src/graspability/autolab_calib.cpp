#include "baseplan/perception/autolab_calib.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"

namespace baseplan::perception {
namespace {

std::string readAll(const std::string& path) {
  return readRegularFile(path, "autolab_core calibration file", kMaxTextFileBytes);
}

double number(const std::string& text, const std::string& path, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*([-+0-9.eE]+)");
  std::smatch m;
  if (!std::regex_search(text, m, re))
    throw InputError::field(path, key, "a number", "no such key");
  const std::string s = m[1].str();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v))
    throw InputError::field(path, key, "a finite number", "\"" + s + "\"");
  return v;
}

int size(const std::string& text, const std::string& path, const std::string& key) {
  const double v = number(text, path, key);
  if (!(v >= 1 && v <= kMaxImageSide) || v != std::floor(v))
    throw InputError::field(path, key,
                            "a whole number of pixels in [1, " + std::to_string(kMaxImageSide) + "]",
                            std::to_string(v));
  return static_cast<int>(v);
}

}  // namespace

CameraIntrinsics loadAutolabIntrinsics(const std::string& path) {
  const std::string text = readAll(path);
  CameraIntrinsics K;
  K.fx = number(text, path, "_fx");
  K.fy = number(text, path, "_fy");
  K.cx = number(text, path, "_cx");
  K.cy = number(text, path, "_cy");
  K.width = size(text, path, "_width");
  K.height = size(text, path, "_height");
  if (const std::string e = K.validate(); !e.empty())
    throw InputError::field(path, "intrinsics", "valid intrinsics", e);
  return K;
}

Eigen::Isometry3d loadAutolabTransform(const std::string& path) {
  std::istringstream in(readAll(path));
  std::string from, to;
  if (!(in >> from >> to)) throw InputError::field(path, "frames", "two frame names", "fewer");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Vector3d t;
  Eigen::Matrix3d R;
  if (!(in >> t.x() >> t.y() >> t.z()) || !t.allFinite())
    throw InputError::field(path, "translation", "three finite numbers", "fewer or not finite");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!(in >> R(r, c)) || !std::isfinite(R(r, c)))
        throw InputError::field(path, "rotation", "nine finite numbers", "fewer or not finite");
  const double err = (R * R.transpose() - Eigen::Matrix3d::Identity()).norm();
  if (err > 1e-4 || R.determinant() < 0)
    throw InputError::field(path, "rotation", "an orthonormal right-handed matrix",
                            "|R R^T - I| = " + std::to_string(err));
  // Re-orthonormalise (the file has 6 decimals).
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  X.linear() = svd.matrixU() * svd.matrixV().transpose();
  X.translation() = t;
  return X;
}

}  // namespace baseplan::perception
