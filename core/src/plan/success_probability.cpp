#include "baseplan/plan/success_probability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "baseplan/common/error.h"

namespace baseplan::plan {

namespace {

double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

void check(const grid::BaseGrid& grid, const grid::RegionMask& mask,
           const SuccessModelOptions& options, const char* what) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError(std::string(what) + ": options." + err);
  const std::string gerr = grid.validate();
  if (!gerr.empty()) throw InputError::field(what, "grid", "a valid BaseGrid", gerr);
  if (mask.size() != grid.size())
    throw InputError::field(what, "mask.size()", std::to_string(grid.size()) + " cells",
                            std::to_string(mask.size()));
}

CellBox clipToGrid(const grid::BaseGrid& grid, const CellBox& b) {
  return b.intersect(CellBox{0, grid.nx - 1, 0, grid.ny - 1});
}

// Tight box of the members inside `box` (empty box when none).
CellBox tightBox(const grid::BaseGrid& grid, const grid::RegionMask& mask, const CellBox& box) {
  CellBox b{grid.nx, -1, grid.ny, -1};
  for (int iy = box.y0; iy <= box.y1; ++iy) {
    const std::uint8_t* row = mask.cells.data() + static_cast<size_t>(iy) * grid.nx;
    for (int ix = box.x0; ix <= box.x1; ++ix)
      if (row[ix]) {
        b.x0 = std::min(b.x0, ix);
        b.x1 = std::max(b.x1, ix);
        b.y0 = std::min(b.y0, iy);
        b.y1 = std::max(b.y1, iy);
      }
  }
  return b;
}

}  // namespace

std::string SuccessModelOptions::validate() const {
  if (!(sigma >= 0) || !std::isfinite(sigma))
    return "sigma: expected a non-negative number of metres, got " + std::to_string(sigma);
  if (!(kernel_extent >= 4) || !std::isfinite(kernel_extent))
    return "kernel_extent: expected >= 4 (standard deviations), got " +
           std::to_string(kernel_extent);
  return {};
}

double SuccessModelOptions::axisStd() const { return sigma / std::sqrt(M_PI / 2.0); }

double SuccessMap::at(int ix, int iy) const {
  if (box.empty() || ix < box.x0 || ix > box.x1 || iy < box.y0 || iy > box.y1) return 0.0;
  return p[static_cast<size_t>(iy - box.y0) * nx + (ix - box.x0)];
}

SuccessMap successMap(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                      const CellBox& members, const SuccessModelOptions& options, int margin) {
  check(grid, mask, options, "successMap");
  if (margin < 0)
    throw InputError::field("successMap", "margin", ">= 0 cells", std::to_string(margin));
  SuccessMap out;
  const CellBox in = tightBox(grid, mask, clipToGrid(grid, members));
  if (in.empty()) return out;
  const double s = options.axisStd(), h = grid.step;
  // Kernel radius in cells; s = 0 degenerates to the mask itself.
  const int R = s > 0 ? static_cast<int>(std::ceil(options.kernel_extent * s / h)) : 0;
  // The output box; the source is the same box (cells beyond the members are zeros, and
  // BORDER_CONSTANT makes everything outside it zero too: cells outside the grid are
  // non-members).
  out.box = clipToGrid(grid, CellBox{in.x0 - margin, in.x1 + margin, in.y0 - margin, in.y1 + margin});
  out.nx = out.box.x1 - out.box.x0 + 1;
  const int ny = out.box.y1 - out.box.y0 + 1;
  cv::Mat src(ny, out.nx, CV_64F, cv::Scalar(0));
  for (int iy = in.y0; iy <= in.y1; ++iy) {
    const std::uint8_t* row = mask.cells.data() + static_cast<size_t>(iy) * grid.nx;
    double* dst = src.ptr<double>(iy - out.box.y0);
    for (int ix = in.x0; ix <= in.x1; ++ix) dst[ix - out.box.x0] = row[ix] ? 1.0 : 0.0;
  }
  cv::Mat dst;
  if (R > 0) {
    cv::Mat k(2 * R + 1, 1, CV_64F);
    for (int j = -R; j <= R; ++j)
      k.at<double>(j + R) = Phi((j + 0.5) * h / s) - Phi((j - 0.5) * h / s);
    cv::sepFilter2D(src, dst, CV_64F, k, k, cv::Point(-1, -1), 0.0, cv::BORDER_CONSTANT);
  } else {
    dst = src;
  }
  out.p.resize(static_cast<size_t>(out.nx) * ny);
  for (int r = 0; r < ny; ++r) {
    const double* d = dst.ptr<double>(r);
    std::copy(d, d + out.nx, out.p.data() + static_cast<size_t>(r) * out.nx);
  }
  return out;
}

double successProbabilityAt(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                            const CellBox& members, const Eigen::Vector2d& p_Map,
                            const SuccessModelOptions& options) {
  check(grid, mask, options, "successProbabilityAt");
  if (!p_Map.allFinite())
    throw InputError::field("successProbabilityAt", "p_Map", "a finite Map point",
                            "a NaN or infinite value");
  const CellBox in = tightBox(grid, mask, clipToGrid(grid, members));
  if (in.empty()) return 0.0;
  const double s = options.axisStd(), h = grid.step;
  // Per-axis mass of each column / row of the box: sum_c fx[c_x] fy[c_y].
  auto mass = [&](double centre, double x) {
    if (s > 0) return Phi((centre + 0.5 * h - x) / s) - Phi((centre - 0.5 * h - x) / s);
    return (x >= centre - 0.5 * h && x < centre + 0.5 * h) ? 1.0 : 0.0;  // the point's own square
  };
  std::vector<double> fx(in.x1 - in.x0 + 1), fy(in.y1 - in.y0 + 1);
  for (int ix = in.x0; ix <= in.x1; ++ix)
    fx[ix - in.x0] = mass(grid.origin_x + h * ix, p_Map.x());
  for (int iy = in.y0; iy <= in.y1; ++iy)
    fy[iy - in.y0] = mass(grid.origin_y + h * iy, p_Map.y());
  double sum = 0;
  for (int iy = in.y0; iy <= in.y1; ++iy) {
    const std::uint8_t* row = mask.cells.data() + static_cast<size_t>(iy) * grid.nx;
    double r = 0;
    for (int ix = in.x0; ix <= in.x1; ++ix)
      if (row[ix]) r += fx[ix - in.x0];
    sum += r * fy[iy - in.y0];
  }
  return std::clamp(sum, 0.0, 1.0);
}

MaxSuccess maxSuccessCell(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                          const SuccessMap& map, const Eigen::Vector2d& tie_point) {
  MaxSuccess best;
  if (mask.size() != grid.size())
    throw InputError::field("maxSuccessCell", "mask.size()", std::to_string(grid.size()) + " cells",
                            std::to_string(mask.size()));
  if (map.box.empty()) return best;
  // Two passes, so that the tolerance cannot chain: the maximum, then the nearest of the cells
  // within 1e-12 of it (scan order = ascending index breaks the remaining ties).
  double pmax = -1;
  for (int iy = map.box.y0; iy <= map.box.y1; ++iy)
    for (int ix = map.box.x0; ix <= map.box.x1; ++ix)
      if (mask.test(grid.index(ix, iy))) pmax = std::max(pmax, map.at(ix, iy));
  if (pmax < 0) return best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int iy = map.box.y0; iy <= map.box.y1; ++iy)
    for (int ix = map.box.x0; ix <= map.box.x1; ++ix) {
      const int c = grid.index(ix, iy);
      if (!mask.test(c) || map.at(ix, iy) < pmax - 1e-12) continue;
      const double d2 = (grid.cellCentre(ix, iy) - tie_point).squaredNorm();
      if (d2 < best_d2) {
        best.cell = c;
        best.p = map.at(ix, iy);
        best_d2 = d2;
      }
    }
  if (best.cell >= 0) best.position = grid.cellCentre(best.cell);
  return best;
}

}  // namespace baseplan::plan
