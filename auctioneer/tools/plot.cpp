#include "plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace iq::alloc::plot {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(225, 225, 225);

double NiceStep(double range, int target) {
  const double raw = range / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  return nice * mag;
}

std::string Format(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::fabs(v) < 1e-9 * step) v = 0.0;  // a tick at zero reached from below is "-0" otherwise
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v + 0.0);
  return buf;
}

void Text(cv::Mat& img, const std::string& s, cv::Point p, double scale, int align_x, int align_y,
          const cv::Scalar& color = kBlack, int thickness = 1) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, thickness, &base);
  p.x -= align_x == 0 ? 0 : align_x == 1 ? sz.width / 2 : sz.width;
  p.y += align_y == 0 ? sz.height : align_y == 1 ? sz.height / 2 : 0;
  cv::putText(img, s, p, kFont, scale, color, thickness, cv::LINE_AA);
}

void Marker(cv::Mat& img, cv::Point p, int kind, const cv::Scalar& c) {
  const int r = 4;
  switch (kind % 4) {
    case 0: cv::circle(img, p, r, c, cv::FILLED, cv::LINE_AA); break;
    case 1: cv::rectangle(img, {p.x - r, p.y - r}, {p.x + r, p.y + r}, c, cv::FILLED); break;
    case 2: {
      std::vector<cv::Point> t{{p.x, p.y - r - 1}, {p.x - r, p.y + r}, {p.x + r, p.y + r}};
      cv::fillConvexPoly(img, t, c, cv::LINE_AA);
      break;
    }
    default: {
      std::vector<cv::Point> d{{p.x, p.y - r - 1}, {p.x - r - 1, p.y}, {p.x, p.y + r + 1}, {p.x + r + 1, p.y}};
      cv::fillConvexPoly(img, d, c, cv::LINE_AA);
    }
  }
}

}  // namespace

cv::Scalar MethodColor(int index) {
  static const cv::Scalar kColors[] = {{200, 90, 30}, {40, 40, 220}, {30, 150, 240}, {140, 60, 150}, {60, 160, 60}, {90, 90, 90}};
  return kColors[index % 6];
}

cv::Mat NewFigure(int width, int height, const std::string& title) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  Text(img, title, {width / 2, 10}, 0.7, 1, 0, kBlack, 2);
  return img;
}

void DrawPanel(cv::Mat& img, const cv::Rect& area, const Panel& panel) {
  const int left = area.x + 70, right = area.x + area.width - 15;
  const int top = area.y + 40, bottom = area.y + area.height - 55;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  auto ty = [&](double v) { return panel.log_y ? std::log10(std::max(v, 1e-12)) : v; };
  for (const Series& s : panel.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      const double e = s.err.empty() ? 0.0 : s.err[i];
      ymin = std::min(ymin, ty(s.y[i] - e));
      ymax = std::max(ymax, ty(s.y[i] + e));
    }
  }
  if (!std::isfinite(xmin)) { xmin = 0; xmax = 1; ymin = 0; ymax = 1; }
  if (!std::isnan(panel.y_min)) ymin = ty(panel.y_min);
  if (!std::isnan(panel.y_max)) ymax = ty(panel.y_max);
  if (xmax - xmin < 1e-12) { xmin -= 1; xmax += 1; }
  if (ymax - ymin < 1e-12) { ymin -= 0.5; ymax += 0.5; }
  const double xpad = 0.04 * (xmax - xmin);
  xmin -= xpad;
  xmax += xpad;
  const double ypad = 0.05 * (ymax - ymin);
  if (std::isnan(panel.y_min)) ymin -= ypad;
  if (std::isnan(panel.y_max)) ymax += ypad;
  auto px = [&](double x) { return static_cast<int>(std::lround(left + (x - xmin) / (xmax - xmin) * (right - left))); };
  auto py = [&](double y) { return static_cast<int>(std::lround(bottom - (ty(y) - ymin) / (ymax - ymin) * (bottom - top))); };
  auto py_raw = [&](double yt) { return static_cast<int>(std::lround(bottom - (yt - ymin) / (ymax - ymin) * (bottom - top))); };

  // grid and ticks
  const double xs = NiceStep(xmax - xmin, 7), ys = NiceStep(ymax - ymin, 6);
  for (double v = std::ceil(xmin / xs) * xs; v <= xmax + 1e-9; v += xs) {
    const int x = px(v);
    cv::line(img, {x, top}, {x, bottom}, kGrid, 1);
    cv::line(img, {x, bottom}, {x, bottom + 5}, kBlack, 1);
    Text(img, Format(v, xs), {x, bottom + 8}, 0.42, 1, 0);
  }
  for (double v = std::ceil(ymin / ys) * ys; v <= ymax + 1e-9; v += ys) {
    const int y = py_raw(v);
    cv::line(img, {left, y}, {right, y}, kGrid, 1);
    cv::line(img, {left - 5, y}, {left, y}, kBlack, 1);
    const std::string label = panel.log_y ? "1e" + Format(v, ys) : Format(v, ys);
    Text(img, label, {left - 8, y}, 0.42, 2, 1);
  }
  cv::rectangle(img, {left, top}, {right, bottom}, kBlack, 1);
  Text(img, panel.title, {(left + right) / 2, area.y + 12}, 0.5, 1, 0, kBlack, 1);
  Text(img, panel.x_label, {(left + right) / 2, bottom + 30}, 0.48, 1, 0);
  {  // rotated y label
    int base = 0;
    const cv::Size sz = cv::getTextSize(panel.y_label, kFont, 0.48, 1, &base);
    cv::Mat t(sz.height + base + 4, sz.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(t, panel.y_label, {2, sz.height + 1}, kFont, 0.48, kBlack, 1, cv::LINE_AA);
    cv::Mat r;
    cv::rotate(t, r, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int x0 = area.x + 4, y0 = (top + bottom) / 2 - r.rows / 2;
    if (x0 >= 0 && y0 >= 0 && x0 + r.cols <= img.cols && y0 + r.rows <= img.rows) r.copyTo(img(cv::Rect(x0, y0, r.cols, r.rows)));
  }
  // data, clipped to the axes
  cv::Mat roi = img(cv::Rect(left, top, right - left + 1, bottom - top + 1));
  const cv::Point off(left, top);
  std::vector<cv::Point> drawn;  // points along every series' line, in image coordinates
  for (const Series& s : panel.series) {
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      pts.push_back(cv::Point(px(s.x[i]), py(s.y[i])) - off);
      if (!s.err.empty() && s.err[i] > 0) {
        const int x = px(s.x[i]) - left;
        const int y0 = py(s.y[i] - s.err[i]) - top, y1 = py(s.y[i] + s.err[i]) - top;
        cv::line(roi, {x, y0}, {x, y1}, s.color, 1, cv::LINE_AA);
        cv::line(roi, {x - 4, y0}, {x + 4, y0}, s.color, 1, cv::LINE_AA);
        cv::line(roi, {x - 4, y1}, {x + 4, y1}, s.color, 1, cv::LINE_AA);
      }
    }
    if (s.line && pts.size() > 1) cv::polylines(roi, pts, false, s.color, 2, cv::LINE_AA);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      drawn.push_back(pts[i] + off);
      if (!s.line || i + 1 == pts.size()) continue;
      for (int k = 1; k < 16; ++k) drawn.push_back(pts[i] + (pts[i + 1] - pts[i]) * (k / 16.0) + off);
    }
    for (const cv::Point& p : pts) Marker(roi, p, s.marker, s.color);
  }
  // legend: inside the axes, in the corner that hides the fewest points of the data
  int lw = 0;
  for (const Series& s : panel.series) {
    int base = 0;
    lw = std::max(lw, cv::getTextSize(s.name, kFont, 0.45, 1, &base).width);
  }
  if (panel.series.empty()) return;
  const int box_w = 44 + lw, box_h = 10 + 18 * static_cast<int>(panel.series.size());
  const cv::Rect corners[] = {{left + 6, bottom - 2 - box_h, box_w, box_h},
                              {left + 6, top + 4, box_w, box_h},
                              {right - 6 - box_w, top + 4, box_w, box_h},
                              {right - 6 - box_w, bottom - 2 - box_h, box_w, box_h}};
  cv::Rect box = corners[0];
  std::size_t fewest = std::numeric_limits<std::size_t>::max();
  for (const cv::Rect& c : corners) {
    const auto n = static_cast<std::size_t>(
        std::count_if(drawn.begin(), drawn.end(), [&](const cv::Point& p) { return c.contains(p); }));
    if (n < fewest) {
      fewest = n;
      box = c;
    }
  }
  cv::rectangle(img, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img, box, cv::Scalar(160, 160, 160), 1);
  int ly = box.y + 14;
  for (const Series& s : panel.series) {
    if (s.line) cv::line(img, {box.x + 6, ly}, {box.x + 30, ly}, s.color, 2, cv::LINE_AA);
    Marker(img, {box.x + 18, ly}, s.marker, s.color);
    Text(img, s.name, {box.x + 36, ly}, 0.45, 0, 1);
    ly += 18;
  }
}

void Save(const cv::Mat& canvas, const std::string& path) {
  if (!cv::imwrite(path, canvas)) throw std::runtime_error(path + ": cannot write the PNG");
}

}  // namespace iq::alloc::plot
