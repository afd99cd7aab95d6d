#include "baseplan/report/top_view.h"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <memory>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/common/format.h"

namespace baseplan::report {
namespace {

struct Rgb {
  double r, g, b;
};

// Distinct, colour-blind-friendly tray colours (Okabe-Ito, then Tableau).
const std::array<Rgb, 12> kPalette = {{{0.00, 0.45, 0.70},
                                       {0.90, 0.62, 0.00},
                                       {0.00, 0.62, 0.45},
                                       {0.80, 0.47, 0.65},
                                       {0.34, 0.71, 0.91},
                                       {0.84, 0.37, 0.00},
                                       {0.94, 0.89, 0.26},
                                       {0.55, 0.34, 0.29},
                                       {0.50, 0.50, 0.00},
                                       {0.58, 0.40, 0.74},
                                       {0.09, 0.75, 0.81},
                                       {0.74, 0.74, 0.13}}};

Rgb obstacleFill(const std::string& kind) {
  if (kind == "table") return {0.82, 0.71, 0.55};
  if (kind == "shelf") return {0.72, 0.64, 0.58};
  return {0.62, 0.62, 0.62};  // box, cylinder, anything else
}

struct Canvas {
  cairo_t* cr;
  double x0, y1, ppm, left, top;
  double px(double x) const { return left + (x - x0) * ppm; }
  double py(double y) const { return top + (y1 - y) * ppm; }
};

void setColour(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold = false,
          double align = 0.0) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

double textWidth(cairo_t* cr, const std::string& s, double size) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// A tray's line in the legend.
std::string legendLine(const TopViewTray& tray) {
  return tray.id + (tray.target ? ": tray and its base region" : ": not a target") +
         (tray.note.empty() ? "" : " (" + tray.note + ")");
}

// A label on a white box, so that it stays readable over regions and lines.
void label(cairo_t* cr, double x, double y, const std::string& s, double size, const Rgb& colour,
           bool bold = false) {
  const double w = textWidth(cr, s, size);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, x - 2, y - size, w + 4, size * 1.3);
  cairo_fill(cr);
  setColour(cr, colour);
  text(cr, x, y, s, size, bold);
}

std::array<Eigen::Vector2d, 4> rectangleCorners(const Eigen::Vector2d& c, const Eigen::Vector2d& h,
                                                double yaw) {
  const Eigen::Rotation2Dd R(yaw);
  return {c + R * Eigen::Vector2d(-h.x(), -h.y()), c + R * Eigen::Vector2d(h.x(), -h.y()),
          c + R * Eigen::Vector2d(h.x(), h.y()), c + R * Eigen::Vector2d(-h.x(), h.y())};
}

void polygonPath(const Canvas& k, const std::array<Eigen::Vector2d, 4>& pts) {
  cairo_move_to(k.cr, k.px(pts[0].x()), k.py(pts[0].y()));
  for (int i = 1; i < 4; ++i) cairo_line_to(k.cr, k.px(pts[i].x()), k.py(pts[i].y()));
  cairo_close_path(k.cr);
}

std::array<Eigen::Vector2d, 4> trayCorners(const TopViewTray& t) {
  const Eigen::Vector2d c = t.X_MapTray.translation().head<2>();
  const Eigen::Matrix3d R = t.X_MapTray.linear();
  return rectangleCorners(c, 0.5 * t.footprint, std::atan2(R(1, 0), R(0, 0)));
}

// The cells of a mask as one path of squares.
void maskPath(const Canvas& k, const grid::BaseGrid& g, const grid::RegionMask& m) {
  const double s = g.step * k.ppm;
  for (int i = 0; i < g.size(); ++i) {
    if (!m.test(i)) continue;
    const Eigen::Vector2d c = g.cellCentre(i);
    cairo_rectangle(k.cr, k.px(c.x()) - 0.5 * s, k.py(c.y()) - 0.5 * s, s, s);
  }
}

void arrowHead(cairo_t* cr, double x, double y, double dx, double dy, double size) {
  const double n = std::hypot(dx, dy);
  if (n < 1e-9) return;
  dx /= n;
  dy /= n;
  cairo_move_to(cr, x + dx * size, y + dy * size);
  cairo_line_to(cr, x - dy * 0.6 * size, y + dx * 0.6 * size);
  cairo_line_to(cr, x + dy * 0.6 * size, y - dx * 0.6 * size);
  cairo_close_path(cr);
  cairo_fill(cr);
}

double niceTick(double span_m, double ppm) {
  for (double t : {0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0})
    if (t * ppm >= 55) return t;
  return 20.0;
}

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string TopViewOptions::validate() const {
  if (!(pixels_per_metre >= 0) || !std::isfinite(pixels_per_metre))
    return "pixels_per_metre: expected >= 0 (0: automatic)";
  if (max_map_pixels < 100 || max_map_pixels > 8000)
    return "max_map_pixels: expected 100..8000, got " + std::to_string(max_map_pixels);
  return {};
}

std::string renderTopView(const TopView& v, const TopViewOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("renderTopView: options." + why);
  const bool has_grid = v.grid.nx > 0 && v.grid.ny > 0;
  for (const auto& t : v.trays)
    if (t.region.size() != 0 && t.region.size() != v.grid.size())
      throw InputError::field("renderTopView", "trays[" + t.id + "].region",
                              std::to_string(v.grid.size()) + " cells",
                              std::to_string(t.region.size()));
  for (const auto& s : v.stops)
    if (s.intersection.size() != 0 && s.intersection.size() != v.grid.size())
      throw InputError::field("renderTopView", "stops.intersection",
                              std::to_string(v.grid.size()) + " cells",
                              std::to_string(s.intersection.size()));

  // World bounds: the grid, every obstacle, tray, stop and route point, start and goal.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  const auto grow = [&](const Eigen::Vector2d& p, double r = 0.0) {
    lo = lo.cwiseMin(p - Eigen::Vector2d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector2d::Constant(r));
  };
  // Regions: only their cells (the grid covers every tray's whole reach, behind furniture too).
  for (const auto& t : v.trays)
    for (int i = 0; i < t.region.size(); ++i)
      if (t.region.test(i)) grow(v.grid.cellCentre(i), 0.5 * v.grid.step);
  for (const auto& o : v.obstacles) {
    if (o.radius >= 0)
      grow(o.centre, o.radius);
    else
      for (const auto& p : rectangleCorners(o.centre, o.half_extents, o.yaw)) grow(p);
  }
  for (const auto& t : v.trays) grow(t.X_MapTray.translation().head<2>(), 0.5 * t.footprint.norm());
  for (const auto& s : v.stops) grow(s.position, s.radius);
  for (const auto& p : v.route) grow(p);
  if (v.has_start) grow(v.start, 0.1);
  if (v.has_goal) grow(v.goal, 0.1);
  if (!lo.allFinite()) {
    lo = {-1, -1};
    hi = {1, 1};
  }
  lo -= Eigen::Vector2d::Constant(0.25);
  hi += Eigen::Vector2d::Constant(0.25);
  const Eigen::Vector2d span = hi - lo;
  double ppm = options.pixels_per_metre;
  if (ppm <= 0) ppm = std::clamp(1100.0 / span.maxCoeff(), 60.0, 400.0);
  ppm = std::min(ppm, options.max_map_pixels / span.maxCoeff());

  // The legend is as wide as its longest line (a tray's with its "not served" note can be long).
  double legend_w = 330;
  {
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> scratch(
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1), &cairo_surface_destroy);
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> measure(cairo_create(scratch.get()),
                                                               &cairo_destroy);
    for (const TopViewTray& tray : v.trays)
      legend_w = std::max(legend_w, 30 + textWidth(measure.get(), legendLine(tray), 12) + 16);
  }
  const double left = 70, top = 64, bottom = 56;
  const int map_w = static_cast<int>(std::ceil(span.x() * ppm));
  const int map_h = static_cast<int>(std::ceil(span.y() * ppm));
  const int legend_rows = 9 + static_cast<int>(v.trays.size());
  const int width = static_cast<int>(left + map_w + 20 + legend_w);
  const int height = static_cast<int>(std::max(top + map_h + bottom, top + 22.0 * legend_rows + 40));

  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()),
                                                             &cairo_destroy);
  cairo_t* cr = context.get();
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw InputError("renderTopView: cannot create a " + std::to_string(width) + " x " +
                     std::to_string(height) + " image");
  const Canvas k{cr, lo.x(), hi.y(), ppm, left, top};
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Map area: background, metre grid lines.
  cairo_rectangle(cr, left, top, map_w, map_h);
  cairo_set_source_rgb(cr, 0.985, 0.985, 0.985);
  cairo_fill(cr);
  const double tick = niceTick(span.maxCoeff(), ppm);
  cairo_set_line_width(cr, 1.0);
  for (double x = std::ceil(lo.x() / tick) * tick; x <= hi.x(); x += tick) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, k.px(x), top);
    cairo_line_to(cr, k.px(x), top + map_h);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, k.px(x), top + map_h + 16, fixed(x, tick < 1 ? 2 : 0), 11, false, 0.5);
  }
  for (double y = std::ceil(lo.y() / tick) * tick; y <= hi.y(); y += tick) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, k.py(y));
    cairo_line_to(cr, left + map_w, k.py(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, left - 6, k.py(y) + 4, fixed(y, tick < 1 ? 2 : 0), 11, false, 1.0);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, left + 0.5 * map_w, top + map_h + 38, "x [m] (" + v.frame_id + " frame)", 13, false,
       0.5);
  cairo_save(cr);
  cairo_translate(cr, 22, top + 0.5 * map_h);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, "y [m]", 13, false, 0.5);
  cairo_restore(cr);

  cairo_save(cr);
  cairo_rectangle(cr, left, top, map_w, map_h);
  cairo_clip(cr);
  // Obstacles (filled, outlined).
  for (const auto& o : v.obstacles) {
    cairo_new_path(cr);
    if (o.radius >= 0)
      cairo_arc(cr, k.px(o.centre.x()), k.py(o.centre.y()), o.radius * ppm, 0, 2 * M_PI);
    else
      polygonPath(k, rectangleCorners(o.centre, o.half_extents, o.yaw));
    setColour(cr, obstacleFill(o.kind));
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.35, 0.30, 0.25);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
  }
  // Base regions, per target tray in its colour.
  for (std::size_t t = 0; t < v.trays.size(); ++t) {
    if (!has_grid || v.trays[t].region.size() == 0) continue;
    maskPath(k, v.grid, v.trays[t].region);
    setColour(cr, kPalette[t % kPalette.size()], 0.28);
    cairo_fill(cr);
  }
  // The stops' intersections: darker over the regions.
  for (const auto& s : v.stops) {
    if (!has_grid || s.intersection.size() == 0) continue;
    maskPath(k, v.grid, s.intersection);
    cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.22);
    cairo_fill(cr);
  }
  // Trays: targets solid in their colour, others dashed grey.
  for (std::size_t t = 0; t < v.trays.size(); ++t) {
    const TopViewTray& tray = v.trays[t];
    polygonPath(k, trayCorners(tray));
    cairo_set_source_rgba(cr, 1, 1, 1, 0.6);
    cairo_fill_preserve(cr);
    if (tray.target) {
      setColour(cr, kPalette[t % kPalette.size()]);
      cairo_set_line_width(cr, 2.5);
    } else {
      const double dash[] = {5.0, 4.0};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
      cairo_set_line_width(cr, 1.5);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    const Eigen::Vector2d c = tray.X_MapTray.translation().head<2>();
    label(cr, k.px(c.x()) - 0.5 * textWidth(cr, tray.id, 12), k.py(c.y()) + 4, tray.id, 12,
          tray.target ? kPalette[t % kPalette.size()] : Rgb{0.4, 0.4, 0.4}, tray.target);
  }
  // Route with its direction.
  if (v.route.size() >= 2) {
    cairo_set_source_rgb(cr, 0.05, 0.15, 0.55);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, k.px(v.route[0].x()), k.py(v.route[0].y()));
    for (std::size_t i = 1; i < v.route.size(); ++i)
      cairo_line_to(cr, k.px(v.route[i].x()), k.py(v.route[i].y()));
    cairo_stroke(cr);
    for (std::size_t i = 1; i < v.route.size(); ++i) {
      const Eigen::Vector2d a = v.route[i - 1], b = v.route[i];
      if ((b - a).norm() * ppm < 40) continue;
      const Eigen::Vector2d m = 0.5 * (a + b);
      arrowHead(cr, k.px(m.x()), k.py(m.y()), (b - a).x(), -(b - a).y(), 9);
    }
  }
  // Stops: inscribed circle (dashed), heading, number.
  for (std::size_t i = 0; i < v.stops.size(); ++i) {
    const TopViewStop& s = v.stops[i];
    const double x = k.px(s.position.x()), y = k.py(s.position.y());
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    cairo_set_line_width(cr, 1.5);
    cairo_new_path(cr);
    cairo_arc(cr, x, y, s.radius * ppm, 0, 2 * M_PI);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    const double L = 0.22 * ppm;
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + L * std::cos(s.yaw), y - L * std::sin(s.yaw));
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    arrowHead(cr, x + L * std::cos(s.yaw), y - L * std::sin(s.yaw), std::cos(s.yaw),
              -std::sin(s.yaw), 7);
    cairo_new_path(cr);
    cairo_arc(cr, x, y, 11, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    text(cr, x, y + 5, std::to_string(i + 1), 13, true, 0.5);
  }
  // Start and goal.
  if (v.has_start) {
    const double x = k.px(v.start.x()), y = k.py(v.start.y());
    cairo_move_to(cr, x, y - 9);
    cairo_line_to(cr, x + 8, y + 6);
    cairo_line_to(cr, x - 8, y + 6);
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, 0.0, 0.6, 0.2);
    cairo_fill(cr);
    label(cr, x + 10, y + 4, "start", 12, {0.0, 0.45, 0.15}, true);
  }
  if (v.has_goal) {
    const double x = k.px(v.goal.x()), y = k.py(v.goal.y());
    cairo_rectangle(cr, x - 7, y - 7, 14, 14);
    cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
    cairo_fill(cr);
    label(cr, x + 10, y + 4, "goal", 12, {0.7, 0.05, 0.05}, true);
  }
  // Scale bar, bottom left.
  {
    const double bar = tick >= 1 ? tick : 1.0;
    const double x = left + 14, y = top + map_h - 16;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_rectangle(cr, x - 6, y - 22, bar * ppm + 12, 30);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + bar * ppm, y);
    cairo_stroke(cr);
    text(cr, x + 0.5 * bar * ppm, y - 7, fixed(bar, bar < 1 ? 2 : 0) + " m", 12, true, 0.5);
  }
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left, top, map_w, map_h);
  cairo_stroke(cr);

  // Title.
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, left, 26, v.title, 18, true);
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  text(cr, left, 48, v.subtitle, 13);

  // Legend.
  double lx = left + map_w + 24, ly = top + 6;
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, lx, ly, "Legend", 14, true);
  ly += 22;
  const auto row = [&](const std::function<void(double, double)>& swatch, const std::string& s) {
    cairo_new_path(cr);
    swatch(lx, ly - 5);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, lx + 30, ly, s, 12);
    ly += 21;
  };
  for (std::size_t t = 0; t < v.trays.size(); ++t) {
    const TopViewTray& tray = v.trays[t];
    row(
        [&](double x, double y) {
          cairo_rectangle(cr, x, y - 7, 22, 14);
          if (tray.target) {
            setColour(cr, kPalette[t % kPalette.size()], 0.28);
            cairo_fill_preserve(cr);
            setColour(cr, kPalette[t % kPalette.size()]);
            cairo_set_line_width(cr, 2.5);
          } else {
            const double dash[] = {4.0, 3.0};
            cairo_set_dash(cr, dash, 2, 0);
            cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
            cairo_set_line_width(cr, 1.5);
          }
          cairo_stroke(cr);
          cairo_set_dash(cr, nullptr, 0, 0);
        },
        legendLine(tray));
  }
  row(
      [&](double x, double y) {
        cairo_rectangle(cr, x, y - 7, 22, 14);
        cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.35);
        cairo_fill(cr);
      },
      "intersection served by a stop");
  row(
      [&](double x, double y) {
        const double dash[] = {4.0, 3.0};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 1.5);
        cairo_new_path(cr);
        cairo_arc(cr, x + 11, y, 8, 0, 2 * M_PI);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        text(cr, x + 11, y + 4, "1", 10, true, 0.5);
      },
      "stop n (route order), inscribed circle");
  row(
      [&](double x, double y) {
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 2);
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + 16, y);
        cairo_stroke(cr);
        arrowHead(cr, x + 16, y, 1, 0, 6);
      },
      "base heading at the stop");
  row(
      [&](double x, double y) {
        cairo_set_source_rgb(cr, 0.05, 0.15, 0.55);
        cairo_set_line_width(cr, 2.5);
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + 22, y);
        cairo_stroke(cr);
        arrowHead(cr, x + 14, y, 1, 0, 7);
      },
      "route, in the direction travelled");
  row(
      [&](double x, double y) {
        cairo_move_to(cr, x + 11, y - 8);
        cairo_line_to(cr, x + 18, y + 6);
        cairo_line_to(cr, x + 4, y + 6);
        cairo_close_path(cr);
        cairo_set_source_rgb(cr, 0.0, 0.6, 0.2);
        cairo_fill(cr);
      },
      "start");
  row(
      [&](double x, double y) {
        cairo_rectangle(cr, x + 5, y - 6, 12, 12);
        cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
        cairo_fill(cr);
      },
      "goal");
  for (const char* kind : {"table", "shelf", "box"}) {
    bool present = false;
    for (const auto& o : v.obstacles) present = present || o.kind == kind ||
                                                (std::string(kind) == "box" && o.kind == "cylinder");
    if (!present) continue;
    row(
        [&](double x, double y) {
          cairo_rectangle(cr, x, y - 7, 22, 14);
          setColour(cr, obstacleFill(kind));
          cairo_fill_preserve(cr);
          cairo_set_source_rgb(cr, 0.35, 0.30, 0.25);
          cairo_set_line_width(cr, 1.2);
          cairo_stroke(cr);
        },
        std::string(kind) == "table" ? "table / bench (top)"
        : std::string(kind) == "shelf" ? "shelf"
                                       : "obstacle");
  }
  ly += 6;
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  text(cr, lx, ly, "Map frame: x right, y up; grid every " + fixed(tick, tick < 1 ? 2 : 0) + " m",
       11);

  cairo_surface_flush(surface.get());
  std::string png;
  if (cairo_surface_write_to_png_stream(surface.get(), appendToString, &png) !=
      CAIRO_STATUS_SUCCESS)
    throw InputError("renderTopView: PNG encoding failed");
  return png;
}

void writeTopView(const std::string& path, const TopView& view, const TopViewOptions& options) {
  writeFileAtomic(path, renderTopView(view, options));
}

}  // namespace baseplan::report
