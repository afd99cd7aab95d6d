#pragma once
// Shared pieces of the _baseplan extension: the numpy conversions used by every binding file and
// the per-module init functions.
//
// Conversions (every binding source includes this header first, so all see the same casters):
//  - Eigen::Isometry3d <-> float64 (4, 4) array (a copy). Input must have last row (0, 0, 0, 1) and
//    an orthonormal rotation block (1e-6); otherwise baseplan.InputError.
//  - grid::RegionMask <-> uint8 array: input of any shape, C order (a (ny, nx) image of a
//    BaseGrid maps to cell iy * nx + ix), nonzero = member; output a flat (nx * ny,) uint8 array
//    (reshape with BaseGrid.reshape or mask.reshape(grid.ny, grid.nx)).
//  - other Eigen types via pybind11/eigen.h, containers via pybind11/stl.h.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/grid/base_grid.h"

namespace pybind11::detail {

template <>
struct type_caster<Eigen::Isometry3d> {
 public:
  PYBIND11_TYPE_CASTER(Eigen::Isometry3d, const_name("numpy.ndarray[numpy.float64[4, 4]]"));

  bool load(handle src, bool convert) {
    if (!convert && !isinstance<array_t<double>>(src)) return false;
    type_caster<Eigen::Matrix4d> m;
    if (!m.load(src, convert)) return false;
    const Eigen::Matrix4d& M = m;
    if (!M.allFinite() || std::abs(M(3, 0)) > 1e-9 || std::abs(M(3, 1)) > 1e-9 ||
        std::abs(M(3, 2)) > 1e-9 || std::abs(M(3, 3) - 1.0) > 1e-9)
      throw baseplan::InputError::field("<python>", "pose",
                                        "a finite 4x4 rigid transform with last "
                                        "row (0, 0, 0, 1)",
                                        "another matrix");
    const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        R.determinant() < 0)
      throw baseplan::InputError::field(
          "<python>", "pose", "a rotation block with R^T R = I, det 1", "a non-orthonormal matrix");
    value.matrix() = M;
    return true;
  }

  static handle cast(const Eigen::Isometry3d& X, return_value_policy, handle) {
    array_t<double> a({4, 4});
    auto r = a.mutable_unchecked<2>();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) r(i, j) = X.matrix()(i, j);
    return a.release();
  }
};

template <>
struct type_caster<baseplan::grid::RegionMask> {
 public:
  PYBIND11_TYPE_CASTER(baseplan::grid::RegionMask, const_name("numpy.ndarray[numpy.uint8]"));

  bool load(handle src, bool convert) {
    if (!isinstance<array>(src) && !convert) return false;
    if (!isinstance<array>(src) && !isinstance<sequence>(src)) return false;
    auto a = array_t<std::uint8_t, array::c_style | array::forcecast>::ensure(src);
    if (!a) return false;
    const auto n = static_cast<std::size_t>(a.size());
    value.cells.resize(n);
    const std::uint8_t* d = a.data();
    for (std::size_t i = 0; i < n; ++i) value.cells[i] = d[i] != 0 ? 1 : 0;
    return true;
  }

  static handle cast(const baseplan::grid::RegionMask& m, return_value_policy, handle) {
    array_t<std::uint8_t> a(static_cast<ssize_t>(m.cells.size()));
    if (!m.cells.empty()) std::copy(m.cells.begin(), m.cells.end(), a.mutable_data());
    return a.release();
  }
};

}  // namespace pybind11::detail

namespace baseplan::python {

namespace py = pybind11;

/// A flat mask as a (ny, nx) uint8 array of `grid` (a copy). Throws InputError on a size mismatch.
py::array_t<std::uint8_t> maskImage(const grid::BaseGrid& grid, const grid::RegionMask& mask);

/// Points as an (N, D) float64 array.
template <int D>
py::array_t<double> pointsArray(const std::vector<Eigen::Matrix<double, D, 1>>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(D)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int j = 0; j < D; ++j) r(i, j) = points[i](j);
  return a;
}

/// An (N, D) array (or a list of length-D sequences) as points.
template <int D>
std::vector<Eigen::Matrix<double, D, 1>> arrayPoints(const py::handle& src) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(src);
  if (!a || (a.size() > 0 && (a.ndim() != 2 || a.shape(1) != D)))
    throw InputError::field("<python>", "points", "an (N, " + std::to_string(D) + ") array",
                            "another shape");
  std::vector<Eigen::Matrix<double, D, 1>> out(a.size() > 0 ? a.shape(0) : 0);
  const double* d = a.data();
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int j = 0; j < D; ++j) out[i](j) = d[i * D + j];
  return out;
}

void bindRobot(py::module_& robot, py::module_& reach, py::module_& ik);
void bindScene(py::module_& scene, py::module_& grasp, py::module_& region);
void bindPlan(py::module_& plan);
void bindPipeline(py::module_& pipeline);
void bindPerception(py::module_& perception);
void bindIo(py::module_& io);
void bindRecorder(py::module_& perception);
void bindSession(py::module_& session);

}  // namespace baseplan::python
