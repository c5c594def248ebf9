#pragma once

/// @file
/// Off-screen rendering of a world through a pinhole camera with OSMesa (software GL).
/// Bodies are lit boxes and cylinders; AprilTags (tag36h11, from the apriltag library) are
/// textured on body faces with a white border and a white quiet zone. GL, OSMesa and apriltag
/// headers stay in renderer.cpp.

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "iq/sim/physics.h"

namespace iq::sim {

/// Pinhole intrinsics, OpenCV convention (pixel centres at integer coordinates), no distortion.
struct CameraModel {
  int width{0};
  int height{0};
  double fx{0}, fy{0}, cx{0}, cy{0};

  /// Square pixels, principal point at the image centre, horizontal field of view `hfov`.
  static CameraModel FromFov(int width, int height, double hfov);
};

/// An 8-bit RGB image, rows top to bottom.
struct Image {
  int width{0};
  int height{0};
  std::vector<std::uint8_t> rgb;  ///< width * height * 3

  /// Luminance (ITU-R BT.601 weights), width * height bytes.
  std::vector<std::uint8_t> ToGray() const;
};

/// Writes an image as PNG. Returns false on failure.
bool WritePng(const Image& image, const std::string& path);

/// Renders bodies off-screen. Owns one OSMesa context; not thread-safe.
class Renderer {
 public:
  /// Creates the OSMesa context. Throws std::runtime_error if that fails.
  /// `tag_size` is the tag's black-square edge in metres (TagMap::tag_size).
  explicit Renderer(double tag_size);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Floor extent (centred on the map origin) and colour.
  void SetFloor(double size_x, double size_y, const Color& color);

  /// Renders `bodies` seen from a camera at `camera_in_map` (REP 103 body axes: x forward along
  /// the optical axis, y left, z up). The body named `hidden` (the camera's own robot) is not
  /// drawn. Cost: O(bodies + pixels).
  Image Render(const std::vector<BodyState>& bodies, const Eigen::Isometry3d& camera_in_map,
               const CameraModel& camera, const std::string& hidden = "");

  /// Pose in the body frame of the centre of the black square of a tag on `face` of a box of
  /// `size`; its x axis is the outward normal (y, z span the face).
  static Eigen::Isometry3d TagInBody(const std::array<double, 3>& size, Face face);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iq::sim
