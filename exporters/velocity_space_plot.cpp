#include "exporters/velocity_space_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/files.h"

namespace eugene::exporters {
namespace {

// Margins [px] around the plot area: room for tick labels, axis titles,
// the title line and the legend.
constexpr int kLeft = 84, kRight = 24, kTop = 92, kBottom = 62;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }
const cv::Scalar kInk = bgr({40, 40, 40});
const cv::Scalar kGrid = bgr({228, 228, 228});
const cv::Scalar kZeroLine = bgr({170, 170, 170});
const cv::Scalar kEdge = bgr({150, 150, 150});
const cv::Scalar kHullFill = bgr({233, 245, 234});
const cv::Scalar kHullLine = bgr({46, 125, 50});
const cv::Scalar kTrace = bgr({245, 124, 0});
const cv::Scalar kTraceOutside = bgr({211, 47, 47});

// 1, 2 or 5 times a power of ten, giving about `target` intervals over `range`.
double nice_step(double range, int target) {
  const double raw = range / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
}

std::string tick_text(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(value) < 0.5 * step ? 0.0 : value);
  return text;
}

cv::Point to_cv(const std::array<int, 2>& p) { return cv::Point(p[0], p[1]); }

void put_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale, const cv::Scalar& colour,
              int thickness = 1) {
  cv::putText(img, text, origin, kFont, scale, colour, thickness, cv::LINE_AA);
}

cv::Size text_size(const std::string& text, double scale, int thickness = 1) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline);
}

void draw_axes(cv::Mat& img, const VelocityPlotLayout& layout, const VelocityPlotSettings& settings) {
  const cv::Rect area(layout.left, layout.top, layout.right - layout.left, layout.bottom - layout.top);
  const double v_step = nice_step(layout.v_max - layout.v_min, 8);
  for (double v = std::ceil(layout.v_min / v_step) * v_step; v <= layout.v_max; v += v_step) {
    const int x = layout.pixel(v, 0.0)[0];
    cv::line(img, {x, layout.top}, {x, layout.bottom}, kGrid, 1);
    cv::line(img, {x, layout.bottom}, {x, layout.bottom + 5}, kInk, 1);
    const std::string text = tick_text(v, v_step);
    put_text(img, text, {x - text_size(text, 0.45).width / 2, layout.bottom + 22}, 0.45, kInk);
  }
  const double unit = settings.omega_in_degrees ? 180.0 / core::kPi : 1.0;
  const double w_step = nice_step((layout.omega_max - layout.omega_min) * unit, 8);
  for (double w = std::ceil(layout.omega_min * unit / w_step) * w_step; w <= layout.omega_max * unit;
       w += w_step) {
    const int y = layout.pixel(layout.v_min, w / unit)[1];
    const bool zero = std::abs(w) < 0.5 * w_step;
    cv::line(img, {layout.left, y}, {layout.right, y}, zero ? kZeroLine : kGrid, 1);
    cv::line(img, {layout.left - 5, y}, {layout.left, y}, kInk, 1);
    const std::string text = tick_text(w, w_step);
    put_text(img, text, {layout.left - 9 - text_size(text, 0.45).width, y + 5}, 0.45, kInk);
  }
  cv::rectangle(img, area, kInk, 1);

  const std::string x_title = "speed v [m/s]";
  put_text(img, x_title,
           {(layout.left + layout.right - text_size(x_title, 0.55).width) / 2, layout.bottom + 48}, 0.55,
           kInk);
  // OpenCV has no rotated text: draw the vertical title upright, then turn it.
  const std::string y_title = std::string("turn rate omega [") +
                              (settings.omega_in_degrees ? "deg/s" : "rad/s") + "]   + = turning left";
  const cv::Size size = text_size(y_title, 0.55);
  cv::Mat upright(size.height + 10, size.width + 4, CV_8UC3, cv::Scalar::all(255));
  put_text(upright, y_title, {2, size.height + 3}, 0.55, kInk);
  cv::Mat turned;
  cv::rotate(upright, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int y0 = std::max(0, (layout.top + layout.bottom - turned.rows) / 2);
  const int rows = std::min(turned.rows, img.rows - y0);
  if (rows > 0 && turned.cols <= img.cols)
    turned.rowRange(0, rows).copyTo(img(cv::Rect(6, y0, turned.cols, rows)));
}

void draw_legend(cv::Mat& img, const VelocityPlotLayout& layout, bool with_trace) {
  struct Item {
    std::string text;
    int kind;  // 0 point, 1 line, 2 filled box
    cv::Scalar colour;
  };
  std::vector<Item> items = {{"gait cycle", 0, bgr(kCycleColour)},
                             {"Delaunay edge", 1, kEdge},
                             {"convex hull (feasible)", 2, kHullLine}};
  if (with_trace) {
    items.push_back({"requested (v, omega)", 1, kTrace});
    items.push_back({"outside hull", 1, kTraceOutside});
  }
  int width = 0;
  for (const Item& item : items) width += 30 + text_size(item.text, 0.45).width + 16;
  int x = layout.right - width + 16;
  const int y = kTop - 14;
  for (const Item& item : items) {
    if (item.kind == 0) {
      cv::circle(img, {x + 10, y - 4}, 5, item.colour, cv::FILLED, cv::LINE_8);
    } else if (item.kind == 1) {
      cv::line(img, {x, y - 4}, {x + 22, y - 4}, item.colour, 2, cv::LINE_AA);
    } else {
      cv::rectangle(img, cv::Rect(x, y - 11, 22, 14), kHullFill, cv::FILLED);
      cv::rectangle(img, cv::Rect(x, y - 11, 22, 14), item.colour, 2);
    }
    put_text(img, item.text, {x + 30, y}, 0.45, kInk);
    x += 30 + text_size(item.text, 0.45).width + 16;
  }
}

void draw_trace(cv::Mat& img, const VelocityPlotLayout& layout, const locomotion::VelocitySpace& space,
                const std::vector<core::Vec2>& trace) {
  if (trace.empty()) return;
  const auto at = [&](const core::Vec2& p) { return to_cv(layout.pixel(p.x(), p.y())); };
  // A segment is red unless both its ends are feasible.
  const auto colour = [&](const core::Vec2& a, const core::Vec2& b) {
    const locomotion::VelocityHull& hull = space.hull();
    return hull.contains(a.x(), a.y(), 1e-9) && hull.contains(b.x(), b.y(), 1e-9) ? kTrace : kTraceOutside;
  };
  for (std::size_t i = 1; i + 1 < trace.size(); ++i)
    cv::line(img, at(trace[i - 1]), at(trace[i]), colour(trace[i - 1], trace[i]), 2, cv::LINE_AA);
  if (trace.size() >= 2) {
    const core::Vec2 &a = trace[trace.size() - 2], &b = trace.back();
    const double length = std::max(1.0, cv::norm(at(b) - at(a)));
    cv::arrowedLine(img, at(a), at(b), colour(a, b), 2, cv::LINE_AA, 0, std::min(1.0, 12.0 / length));
  }
  cv::circle(img, at(trace.front()), 6, kTrace, 2, cv::LINE_AA);
  put_text(img, "start", at(trace.front()) + cv::Point(9, 16), 0.45, kTrace);
}

// Labels go beside their point where they overlap no other label or marker,
// trying four corners in a fixed order (deterministic placement).
void draw_points(cv::Mat& img, const VelocityPlotLayout& layout, const locomotion::VelocitySpace& space,
                 PointLabels labels) {
  std::vector<cv::Rect> taken;
  for (const locomotion::VelocityPoint& p : space.points())
    taken.push_back(cv::Rect(to_cv(layout.pixel(p.v, p.omega)) - cv::Point(7, 7), cv::Size(15, 15)));
  const cv::Rect area(layout.left, layout.top, layout.right - layout.left, layout.bottom - layout.top);
  if (labels != PointLabels::kNone) {
    for (const locomotion::VelocityPoint& p : space.points()) {
      const std::string text =
          labels == PointLabels::kLabel && !p.label.empty() ? p.label : std::to_string(p.id);
      const cv::Size size = text_size(text, 0.4);
      const cv::Point c = to_cv(layout.pixel(p.v, p.omega));
      const std::array<cv::Point, 4> corners = {
          cv::Point(c.x + 8, c.y - 8 - size.height), cv::Point(c.x + 8, c.y + 8),
          cv::Point(c.x - 8 - size.width, c.y - 8 - size.height), cv::Point(c.x - 8 - size.width, c.y + 8)};
      cv::Rect chosen(corners[0], cv::Size(size.width, size.height + 2));
      for (const cv::Point& corner : corners) {
        const cv::Rect box(corner, cv::Size(size.width, size.height + 2));
        const bool free =
            (box & area) == box &&
            std::none_of(taken.begin(), taken.end(), [&](const cv::Rect& r) { return (r & box).area() > 0; });
        if (free) {
          chosen = box;
          break;
        }
      }
      taken.push_back(chosen);
      put_text(img, text, {chosen.x, chosen.y + size.height}, 0.4, kInk);
    }
  }
  for (const locomotion::VelocityPoint& p : space.points()) {
    const cv::Point c = to_cv(layout.pixel(p.v, p.omega));
    cv::circle(img, c, 7, cv::Scalar::all(255), cv::FILLED, cv::LINE_8);
    cv::circle(img, c, 5, bgr(kCycleColour), cv::FILLED, cv::LINE_8);
  }
}

cv::Mat render(const locomotion::VelocitySpace& space, const std::vector<core::Vec2>& trace,
               const VelocityPlotSettings& settings) {
  const VelocityPlotLayout layout = velocity_plot_layout(space, trace, settings);
  cv::Mat img(settings.height, settings.width, CV_8UC3, cv::Scalar::all(255));
  const auto at = [&](double v, double omega) { return to_cv(layout.pixel(v, omega)); };

  std::vector<cv::Point> hull;
  for (const core::Vec2& p : space.hull().vertices()) hull.push_back(at(p.x(), p.y()));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{hull}, kHullFill, cv::LINE_AA);
  draw_axes(img, layout, settings);
  for (const auto& [a, b] : space.edges()) {
    const auto find = [&](int id) {
      return *std::find_if(space.points().begin(), space.points().end(),
                           [id](const locomotion::VelocityPoint& p) { return p.id == id; });
    };
    const locomotion::VelocityPoint &pa = find(a), &pb = find(b);
    cv::line(img, at(pa.v, pa.omega), at(pb.v, pb.omega), kEdge, 1, cv::LINE_AA);
  }
  cv::polylines(img, std::vector<std::vector<cv::Point>>{hull}, true, kHullLine, 2, cv::LINE_AA);
  draw_trace(img, layout, space, trace);
  draw_points(img, layout, space, settings.labels);

  put_text(img, settings.title, {kLeft, 26}, 0.7, kInk, 2);
  char subtitle[200];
  std::snprintf(subtitle, sizeof subtitle,
                "%zu cycles (%zu merged as duplicates), %zu triangles, omega_scale %g m/s per rad/s",
                space.points().size(), space.merged().size(), space.triangles().size(),
                space.settings().omega_scale);
  put_text(img, subtitle, {kLeft, 50}, 0.45, kInk);
  draw_legend(img, layout, !trace.empty());
  return img;
}

}  // namespace

std::array<int, 2> VelocityPlotLayout::pixel(double v, double omega) const {
  const double x = left + (v - v_min) / (v_max - v_min) * (right - left);
  const double y = bottom - (omega - omega_min) / (omega_max - omega_min) * (bottom - top);
  return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
}

VelocityPlotLayout velocity_plot_layout(const locomotion::VelocitySpace& space,
                                        const std::vector<core::Vec2>& trace,
                                        const VelocityPlotSettings& settings) {
  VelocityPlotLayout layout;
  double v_lo = 1e300, v_hi = -1e300, w_lo = 1e300, w_hi = -1e300;
  const auto grow = [&](double v, double omega) {
    v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
    w_lo = std::min(w_lo, omega), w_hi = std::max(w_hi, omega);
  };
  for (const locomotion::VelocityPoint& p : space.points()) grow(p.v, p.omega);
  for (const core::Vec2& p : trace) grow(p.x(), p.y());
  // Some air around the data, and never a zero-width axis.
  const double v_pad = std::max(0.06 * (v_hi - v_lo), 0.05);
  const double w_pad = std::max(0.06 * (w_hi - w_lo), 0.05);
  layout.v_min = v_lo - v_pad, layout.v_max = v_hi + v_pad;
  layout.omega_min = w_lo - w_pad, layout.omega_max = w_hi + w_pad;
  layout.left = kLeft, layout.right = settings.width - kRight;
  layout.top = kTop, layout.bottom = settings.height - kBottom;
  return layout;
}

core::Result<std::string> render_velocity_space_png(const locomotion::VelocitySpace& space,
                                                    const std::vector<core::Vec2>& trace,
                                                    const VelocityPlotSettings& settings) {
  if (settings.width < 320 || settings.width > 8000 || settings.height < 240 || settings.height > 8000)
    return core::fail(core::ErrorCode::kBadInput,
                      "velocity plot: image size must be 320..8000 x 240..8000 px");
  for (const core::Vec2& p : trace)
    if (!p.allFinite())
      return core::fail(core::ErrorCode::kBadInput, "velocity plot: trace has a non-finite value");
  try {
    const cv::Mat img = render(space, trace, settings);
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", img, png, {cv::IMWRITE_PNG_COMPRESSION, 6}))
      return core::fail(core::ErrorCode::kInternal, "velocity plot: PNG encoding failed");
    return std::string(png.begin(), png.end());
  } catch (const std::exception& e) {
    return core::fail(core::ErrorCode::kInternal, std::string("velocity plot: OpenCV failed: ") + e.what());
  }
}

core::Result<void> write_velocity_space_png(const std::filesystem::path& path,
                                            const locomotion::VelocitySpace& space,
                                            const std::vector<core::Vec2>& trace,
                                            const VelocityPlotSettings& settings) {
  auto png = render_velocity_space_png(space, trace, settings);
  if (!png) return std::unexpected(png.error());
  return core::write_file_atomic(path, *png);
}

}  // namespace eugene::exporters
