#include "baseplan/perception/autolab_calib.h"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "baseplan/common/error.h"

namespace baseplan::perception {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError::field(path, "file", "a readable file", "cannot open it");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double number(const std::string& text, const std::string& path, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*([-+0-9.eE]+)");
  std::smatch m;
  if (!std::regex_search(text, m, re))
    throw InputError::field(path, key, "a number", "no such key");
  return std::stod(m[1].str());
}

}  // namespace

CameraIntrinsics loadAutolabIntrinsics(const std::string& path) {
  const std::string text = readAll(path);
  CameraIntrinsics K;
  K.fx = number(text, path, "_fx");
  K.fy = number(text, path, "_fy");
  K.cx = number(text, path, "_cx");
  K.cy = number(text, path, "_cy");
  K.width = static_cast<int>(number(text, path, "_width"));
  K.height = static_cast<int>(number(text, path, "_height"));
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
  if (!(in >> t.x() >> t.y() >> t.z()))
    throw InputError::field(path, "translation", "three numbers", "fewer");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!(in >> R(r, c))) throw InputError::field(path, "rotation", "nine numbers", "fewer");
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
