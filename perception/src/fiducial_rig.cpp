#include "iq/perception/fiducial_rig.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace iq::perception {

std::vector<FiducialDetection> MergeRigDetections(const std::vector<FiducialDetection>& all) {
  std::map<int, const FiducialDetection*> best;
  for (const auto& d : all) {
    auto& b = best[d.tag_id];
    if (!b || d.off_axis < b->off_axis) b = &d;
  }
  std::vector<FiducialDetection> out;
  out.reserve(best.size());
  for (const auto& [id, d] : best) out.push_back(*d);
  return out;
}

FiducialRig::FiducialRig(const TagMap& tag_map, const FiducialConfig& base,
                         const std::vector<RigCamera>& cameras) {
  if (cameras.empty()) throw std::invalid_argument("a fiducial rig needs at least one camera");
  for (const auto& c : cameras) {
    FiducialConfig cfg = base;
    cfg.camera_in_base = c.camera_in_base;
    cfg.fov = c.fov;
    eps_.push_back(std::make_unique<FiducialEps>(tag_map, cfg));
  }
  reported_.assign(eps_.size(), false);
}

std::vector<FiducialDetection> FiducialRig::Detect(int camera, const GrayImageView& image,
                                                   const CameraIntrinsics& intrinsics) {
  auto dets = eps_.at(camera)->Detect(image, intrinsics);
  for (auto& d : dets) d.camera = camera;
  return dets;
}

RigFrame FiducialRig::Flush() {
  RigFrame f;
  f.stamp = stamp_;
  flushed_ = stamp_;
  f.detections = MergeRigDetections(pending_);
  f.cameras_reported = static_cast<int>(std::count(reported_.begin(), reported_.end(), true));
  pending_.clear();
  reported_.assign(reported_.size(), false);
  return f;
}

std::optional<RigFrame> FiducialRig::Add(int camera, double stamp,
                                         std::vector<FiducialDetection> detections) {
  if (camera < 0 || camera >= size()) throw std::out_of_range("no such camera in the rig");
  std::optional<RigFrame> out;
  if (stamp <= flushed_ || stamp < stamp_) return out;  // late: its frame has been given out
  const bool any = std::find(reported_.begin(), reported_.end(), true) != reported_.end();
  if (stamp > stamp_) {
    if (any) out = Flush();  // the previous frame lost an image
    stamp_ = stamp;
  } else if (reported_[camera]) {
    return out;  // the same camera twice for one stamp: keep the first
  }
  reported_[camera] = true;
  for (auto& d : detections) pending_.push_back(std::move(d));
  if (std::all_of(reported_.begin(), reported_.end(), [](bool r) { return r; })) {
    // With one camera `any` is always false, and with more a frame never completes on its first
    // image: at most one frame comes out of one call.
    out = Flush();
  }
  return out;
}

}  // namespace iq::perception
