#include "common/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "common/png_file.hpp"
#include "sfb/core/error.hpp"

namespace sfb::apps {
namespace {

// Blue, red, green, purple, orange, teal, brown, grey (OpenCV's BGR order).
const cv::Scalar kColours[] = {{180, 90, 20}, {40, 40, 200}, {40, 150, 40}, {150, 40, 150},
                               {0, 130, 240}, {150, 150, 0}, {30, 70, 120}, {120, 120, 120}};
constexpr int kPalette = 8;

void draw_marker(cv::Mat& img, cv::Point c, Marker m, const cv::Scalar& colour, bool hollow) {
  const int r = 6, fill = hollow ? 2 : cv::FILLED;
  const auto poly = [&](std::vector<cv::Point> pts) {
    if (hollow)
      cv::polylines(img, pts, true, colour, 2, cv::LINE_AA);
    else
      cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, colour, cv::LINE_AA);
  };
  switch (m) {
    case Marker::kNone:
      return;
    case Marker::kCircle:
      cv::circle(img, c, r, colour, fill, cv::LINE_AA);
      return;
    case Marker::kSquare:
      cv::rectangle(img, c - cv::Point(r - 1, r - 1), c + cv::Point(r - 1, r - 1), colour, fill);
      return;
    case Marker::kTriangle:
      poly({c + cv::Point(0, -r), c + cv::Point(r, r - 1), c + cv::Point(-r, r - 1)});
      return;
    case Marker::kDiamond:
      poly({c + cv::Point(0, -r), c + cv::Point(r, 0), c + cv::Point(0, r), c + cv::Point(-r, 0)});
      return;
    case Marker::kCross:
      cv::line(img, c + cv::Point(-r, -r), c + cv::Point(r, r), colour, 2, cv::LINE_AA);
      cv::line(img, c + cv::Point(-r, r), c + cv::Point(r, -r), colour, 2, cv::LINE_AA);
      return;
    case Marker::kPlus:
      cv::line(img, c + cv::Point(-r, 0), c + cv::Point(r, 0), colour, 2, cv::LINE_AA);
      cv::line(img, c + cv::Point(0, -r), c + cv::Point(0, r), colour, 2, cv::LINE_AA);
      return;
    case Marker::kStar:
      draw_marker(img, c, Marker::kCross, colour, hollow);
      draw_marker(img, c, Marker::kPlus, colour, hollow);
      return;
  }
}

// About five round tick values covering [lo, hi].
std::vector<double> ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  const double step = raw / mag < 2 ? 2 * mag : raw / mag < 5 ? 5 * mag : 10 * mag;
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) t.push_back(v);
  return t;
}

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

}  // namespace

void write_plot_png(const PlotSpec& spec, const std::string& path) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = 0, y1 = -INFINITY;
  for (const Curve& c : spec.curves) {
    for (double v : c.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
    for (double v : c.y) y0 = std::min(y0, v), y1 = std::max(y1, v);
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  y1 += 0.05 * (y1 - y0);
  const bool scatter =
      std::any_of(spec.curves.begin(), spec.curves.end(), [](const Curve& c) { return !c.line; });
  if (scatter) {  // room for the markers at the edges and for the legend
    const double dx = x1 - x0;
    x0 -= 0.05 * dx, x1 += 0.05 * dx;
    y1 += 0.25 * (y1 - y0);
    y0 -= 0.05 * (y1 - y0);
  }

  cv::Mat img(spec.height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 90, right = 20, top = 60, bottom = 60;  // the title, then the y label, above
  const int w = spec.width - left - right, h = spec.height - top - bottom;
  auto px = [&](double x) { return left + static_cast<int>((x - x0) / (x1 - x0) * w); };
  auto py = [&](double y) { return top + h - static_cast<int>((y - y0) / (y1 - y0) * h); };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar ink(30, 30, 30), grid(225, 225, 225);

  for (double t : ticks(x0, x1)) {
    cv::line(img, {px(t), top}, {px(t), top + h}, grid);
    cv::putText(img, label(t), {px(t) - 15, top + h + 20}, font, 0.45, ink);
  }
  for (double t : ticks(y0, y1)) {
    cv::line(img, {left, py(t)}, {left + w, py(t)}, grid);
    cv::putText(img, label(t), {5, py(t) + 5}, font, 0.45, ink);
  }
  cv::rectangle(img, {left, top}, {left + w, top + h}, ink);
  cv::putText(img, spec.title, {left, 24}, font, 0.6, ink);
  cv::putText(img, spec.x_label, {left + w / 2 - 40, spec.height - 15}, font, 0.5, ink);
  cv::putText(img, spec.y_label, {5, top - 10}, font, 0.45, ink);

  int row = 0;
  for (std::size_t c = 0; c < spec.curves.size(); ++c) {
    const Curve& curve = spec.curves[c];
    const cv::Scalar colour =
        kColours[(curve.colour >= 0 ? curve.colour : static_cast<int>(c)) % kPalette];
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < curve.x.size(); ++i)
      pts.emplace_back(px(curve.x[i]), py(curve.y[i]));
    if (curve.line) cv::polylines(img, pts, false, colour, 1, cv::LINE_AA);
    for (const cv::Point& p : pts) draw_marker(img, p, curve.marker, colour, curve.hollow);
    if (curve.label.empty()) continue;
    const cv::Point at{left + w - 260, top + 20 + 18 * row++};
    draw_marker(img, at + cv::Point(-12, -4), curve.marker, colour, curve.hollow);
    cv::putText(img, curve.label, at, font, 0.45, colour);
  }

  write_png_atomically(img, path);
}

}  // namespace sfb::apps
