#pragma once
// Line plots drawn with OpenCV (axes, ticks, labels, legend, error bars), written as PNG.

#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace iq::alloc::plot {

/// One data series. `err` (optional, same length as y) draws +/- error bars.
struct Series {
  std::string name;
  cv::Scalar color;
  std::vector<double> x, y, err;
  bool line{true};     ///< connect the points
  int marker{0};       ///< 0 circle, 1 square, 2 triangle, 3 diamond
};

/// One set of axes.
struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  double y_min{std::numeric_limits<double>::quiet_NaN()};  ///< NaN: from the data
  double y_max{std::numeric_limits<double>::quiet_NaN()};
  bool log_y{false};
};

/// Draws `panel` inside `area` of `canvas` (white background expected).
void DrawPanel(cv::Mat& canvas, const cv::Rect& area, const Panel& panel);

/// A white canvas with `title` centred at the top; returns the canvas.
cv::Mat NewFigure(int width, int height, const std::string& title);

/// Writes the canvas as PNG; throws std::runtime_error on failure.
void Save(const cv::Mat& canvas, const std::string& path);

/// Distinct colours for the methods (BGR).
cv::Scalar MethodColor(int index);

}  // namespace iq::alloc::plot
