#include "iq/perception/fiducial_eps.h"

#include <apriltag.h>
#include <apriltag_pose.h>
#include <tag36h11.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace iq::perception {

struct FiducialEps::Impl {
  apriltag_family_t* family{};
  apriltag_detector_t* detector{};
  ~Impl() {
    if (detector) apriltag_detector_destroy(detector);
    if (family) tag36h11_destroy(family);
  }
};

FiducialEps::FiducialEps(TagMap tag_map, FiducialConfig config)
    : impl_(std::make_unique<Impl>()), tag_map_(std::move(tag_map)), config_(config) {
  if (tag_map_.family() != "tag36h11") throw std::invalid_argument("only tag36h11 is supported");
  impl_->family = tag36h11_create();
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl_->detector, impl_->family, 2);
  impl_->detector->quad_decimate = config_.quad_decimate;
  impl_->detector->quad_sigma = 0.0f;
  impl_->detector->nthreads = config_.threads;
  impl_->detector->refine_edges = 1;
  impl_->detector->decode_sharpening = 0.25;
}

FiducialEps::~FiducialEps() = default;

std::vector<FiducialDetection> FiducialEps::Detect(const GrayImageView& image,
                                                   const CameraIntrinsics& camera) {
  last_out_of_view_ = 0;
  std::vector<FiducialDetection> out;
  if (!image.data || image.width <= 0 || image.height <= 0) return out;
  image_u8_t im{image.width, image.height, image.stride, const_cast<std::uint8_t*>(image.data)};
  zarray_t* dets = apriltag_detector_detect(impl_->detector, &im);

  // Camera optical frame (x right, y down, z forward) in the camera body frame.
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  // Our tag frame (x outward normal, y right seen from the front, z up) in apriltag's tag
  // frame (x right, y down, z into the tag).
  Eigen::Matrix3d at_from_tag;
  at_from_tag << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  const Eigen::Vector3d sensor = config_.camera_in_base.translation();
  const Eigen::Vector3d axis = config_.camera_in_base.linear().col(0);
  const double sensor_yaw = std::atan2(axis.y(), axis.x());

  for (int i = 0; i < zarray_size(dets); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(dets, i, &det);
    if (det->hamming > config_.max_hamming || det->decision_margin < config_.min_decision_margin) {
      continue;
    }
    const auto entity = tag_map_.EntityOf(det->id);
    if (!entity) continue;
    apriltag_detection_info_t info{det, tag_map_.tag_size(), camera.fx, camera.fy, camera.cx,
                                   camera.cy};
    apriltag_pose_t pose{};
    const double err = estimate_tag_pose(&info, &pose);
    Eigen::Matrix3d r;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) r(a, b) = MATD_EL(pose.R, a, b);
    }
    const Eigen::Vector3d t(MATD_EL(pose.t, 0, 0), MATD_EL(pose.t, 1, 0), MATD_EL(pose.t, 2, 0));
    // Debian's libapriltag does not export matd_destroy; a matd_t is one calloc block.
    free(pose.R);
    free(pose.t);

    Eigen::Isometry3d tag_in_optical = Eigen::Isometry3d::Identity();
    tag_in_optical.linear() = r * at_from_tag;
    tag_in_optical.translation() = t;
    Eigen::Isometry3d optical_in_body = Eigen::Isometry3d::Identity();
    optical_in_body.linear() = body_from_optical;
    const Eigen::Isometry3d tag_in_base = config_.camera_in_base * optical_in_body * tag_in_optical;

    // Range and field of view are the sensor's: measured from the sensor origin.
    const Eigen::Vector3d rel = tag_in_base.translation() - sensor;
    const double sensor_range = std::hypot(rel.x(), rel.y());
    const double sensor_bearing = std::remainder(std::atan2(rel.y(), rel.x()) - sensor_yaw, 2 * M_PI);
    if (sensor_range > config_.max_range || std::abs(sensor_bearing) > config_.fov / 2) {
      ++last_out_of_view_;
      continue;
    }
    FiducialDetection d;
    d.tag_id = det->id;
    d.entity = *entity;
    d.tag_in_base = tag_in_base;
    d.range = std::hypot(tag_in_base.translation().x(), tag_in_base.translation().y());
    d.bearing = std::atan2(tag_in_base.translation().y(), tag_in_base.translation().x());
    d.decision_margin = det->decision_margin;
    d.hamming = det->hamming;
    d.pose_error = err;
    d.off_axis = std::abs(sensor_bearing);
    for (int c = 0; c < 4; ++c) d.corners[c] = Eigen::Vector2d(det->p[c][0], det->p[c][1]);
    out.push_back(std::move(d));
  }
  apriltag_detections_destroy(dets);
  return out;
}

std::vector<RelativePositionInfo> FiducialEps::ToInformation(
    const std::vector<FiducialDetection>& detections) {
  std::vector<RelativePositionInfo> out;
  out.reserve(detections.size());
  for (const auto& d : detections) {
    RelativePositionInfo info;
    info.referents = {d.entity, "local"};
    info.x = d.tag_in_base.translation().x();
    info.y = d.tag_in_base.translation().y();
    const Eigen::Vector3d n = d.tag_in_base.linear().col(0);
    info.yaw = std::atan2(n.y(), n.x());
    info.range = d.range;
    info.bearing = d.bearing;
    info.decision_margin = d.decision_margin;
    out.push_back(info);
  }
  return out;
}

}  // namespace iq::perception
