#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "iq/sim/renderer.h"

namespace iq::sim {

bool WritePng(const Image& image, const std::string& path) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return cv::imwrite(path, bgr);
}

}  // namespace iq::sim
