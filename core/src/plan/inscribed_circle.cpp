#include "baseplan/plan/inscribed_circle.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "baseplan/common/error.h"

namespace baseplan::plan {

namespace {

void checkMask(const grid::BaseGrid& grid, const grid::RegionMask& mask, const char* what) {
  const std::string err = grid.validate();
  if (!err.empty()) throw InputError::field(what, "grid", "a valid BaseGrid", err);
  if (mask.size() != grid.size())
    throw InputError::field(what, "mask.size()",
                            std::to_string(grid.size()) + " cells (grid nx*ny)",
                            std::to_string(mask.size()));
}

}  // namespace

int nearestMemberCell(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                      const Eigen::Vector2d& p_Map) {
  checkMask(grid, mask, "nearestMemberCell");
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < mask.size(); ++i) {
    if (!mask.test(i)) continue;
    const double d2 = (grid.cellCentre(i) - p_Map).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

double clearance(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                 const Eigen::Vector2d& p) {
  checkMask(grid, mask, "clearance");
  const double h = grid.step;
  const Eigen::Vector2d f = (p - grid.cellCentre(0)) / h;
  const int cx = static_cast<int>(std::lround(f.x())), cy = static_cast<int>(std::lround(f.y()));
  auto member = [&](int ix, int iy) {
    return ix >= 0 && iy >= 0 && ix < grid.nx && iy < grid.ny && mask.test(grid.index(ix, iy));
  };
  if (!member(cx, cy)) return 0.0;
  // Distance from p to the square of cell (ix, iy).
  auto toSquare = [&](int ix, int iy) {
    const Eigen::Vector2d c = grid.cellCentre(ix, iy);
    const double dx = std::max(std::abs(p.x() - c.x()) - 0.5 * h, 0.0),
                 dy = std::max(std::abs(p.y() - c.y()) - 0.5 * h, 0.0);
    return std::hypot(dx, dy);
  };
  // Rings of Chebyshev distance k around p's cell: every square of ring k + 1 is at least k * h
  // from p (p lies within half a cell of its cell's centre), so the search ends once the best
  // distance found is <= k * h. Cells outside the grid are non-members, so it always ends.
  double best = std::numeric_limits<double>::infinity();
  for (int k = 1;; ++k) {
    for (int iy = cy - k; iy <= cy + k; ++iy)
      for (int ix = cx - k; ix <= cx + k; ++ix) {
        if (std::max(std::abs(ix - cx), std::abs(iy - cy)) != k || member(ix, iy)) continue;
        best = std::min(best, toSquare(ix, iy));
      }
    if (best <= k * h) return best;
  }
}

CellBox boundingBox(const grid::BaseGrid& grid, const grid::RegionMask& mask) {
  checkMask(grid, mask, "boundingBox");
  CellBox b{grid.nx, -1, grid.ny, -1};
  for (int iy = 0; iy < grid.ny; ++iy) {
    const std::uint8_t* row = mask.cells.data() + static_cast<size_t>(iy) * grid.nx;
    for (int ix = 0; ix < grid.nx; ++ix) {
      if (!row[ix]) continue;
      b.x0 = std::min(b.x0, ix);
      b.x1 = std::max(b.x1, ix);
      b.y0 = std::min(b.y0, iy);
      b.y1 = std::max(b.y1, iy);
    }
  }
  return b;
}

InscribedCircle inscribedCircle(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                                const InscribedCircleOptions& options) {
  checkMask(grid, mask, "inscribedCircle");
  return inscribedCircleInBox(grid, mask, CellBox{0, grid.nx - 1, 0, grid.ny - 1}, options);
}

InscribedCircle inscribedCircleInBox(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                                     const CellBox& box, const InscribedCircleOptions& options) {
  checkMask(grid, mask, "inscribedCircleInBox");
  InscribedCircle out;
  const CellBox in = box.intersect(CellBox{0, grid.nx - 1, 0, grid.ny - 1});
  // Tight bounding box and centroid of the members.
  int x0 = grid.nx, x1 = -1, y0 = grid.ny, y1 = -1;
  double sx = 0, sy = 0;
  int n = 0;
  for (int iy = in.y0; iy <= in.y1; ++iy) {
    const std::uint8_t* row = mask.cells.data() + static_cast<size_t>(iy) * grid.nx;
    for (int ix = in.x0; ix <= in.x1; ++ix) {
      if (!row[ix]) continue;
      x0 = std::min(x0, ix);
      x1 = std::max(x1, ix);
      y0 = std::min(y0, iy);
      y1 = std::max(y1, iy);
      sx += ix;
      sy += iy;
      ++n;
    }
  }
  out.cell_count = n;
  if (n == 0) return out;
  out.box = CellBox{x0, x1, y0, y1};
  const double cx = sx / n, cy = sy / n;  // centroid in cell units
  out.centroid = grid.cellCentre(0) + grid.step * Eigen::Vector2d(cx, cy);

  // Bounding box plus a one-cell false border: cells outside the grid are non-members.
  const int w = x1 - x0 + 3, h = y1 - y0 + 3;
  cv::Mat src(h, w, CV_8UC1, cv::Scalar(0));
  for (int iy = y0; iy <= y1; ++iy) {
    const std::uint8_t* row = mask.cells.data() + static_cast<size_t>(iy) * grid.nx;
    std::uint8_t* dst = src.ptr<std::uint8_t>(iy - y0 + 1);
    for (int ix = x0; ix <= x1; ++ix) dst[ix - x0 + 1] = row[ix] ? 255 : 0;
  }
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);

  float dmax = 0.f;
  for (int r = 1; r < h - 1; ++r) {
    const float* d = dist.ptr<float>(r);
    for (int c = 1; c < w - 1; ++c) dmax = std::max(dmax, d[c]);
  }
  // Ties within 1e-4 cell: nearest to the centroid, then lowest grid index (row-major scan order).
  int best_r = -1, best_c = -1;
  double best_c2 = std::numeric_limits<double>::infinity();
  for (int r = 1; r < h - 1; ++r) {
    const float* d = dist.ptr<float>(r);
    for (int c = 1; c < w - 1; ++c) {
      if (d[c] < dmax - 1e-4f) continue;
      const double ex = (x0 + c - 1) - cx, ey = (y0 + r - 1) - cy;
      const double c2 = ex * ex + ey * ey;
      if (c2 < best_c2 - 1e-12) {
        best_c2 = c2;
        best_r = r;
        best_c = c;
      }
    }
  }
  const int ix = x0 + best_c - 1, iy = y0 + best_r - 1;
  out.found = true;
  out.cell = grid.index(ix, iy);
  Eigen::Vector2d offset(0, 0);
  if (options.subcell_refine) {
    // Parabola through (-1, a), (0, b), (1, c): vertex at (a - c) / (2 (a - 2b + c)), per axis.
    auto fit = [](float a, float b, float c) {
      const double den = a - 2.0 * b + c;
      if (den >= -1e-9) return 0.0;  // flat along this axis: keep the cell centre
      return std::clamp((a - c) / (2.0 * den), -0.5, 0.5);
    };
    const float b = dist.at<float>(best_r, best_c);
    offset = Eigen::Vector2d(
        fit(dist.at<float>(best_r, best_c - 1), b, dist.at<float>(best_r, best_c + 1)),
        fit(dist.at<float>(best_r - 1, best_c), b, dist.at<float>(best_r + 1, best_c)));
  }
  out.radius = grid.step * (dmax - 0.5);
  out.centre = grid.cellCentre(ix, iy) + grid.step * offset;
  return out;
}

}  // namespace baseplan::plan
