# Table 7.7 / Fig. 7.16 of Zhang 2012, initial configuration 1: the target goes ahead, rises to the left past a pillar and comes down past a box.
# One tracker r1 (a 60 degree fiducial camera and a 180 degree laser, no localisation) starts
# with the target in view, 1.5 m ahead. The target (AprilTags on its four faces) waits 4 s, then
# follows its path at 0.25 m/s (7.84 m, 31.4 s of motion) and stops at its last waypoint
# (the tracker's goal, "To Goal" of Table 7.7). Pillars and crates (0.8 m, taller than the
# camera at 0.42 m) sit beside its path and occlude it from a tracker that follows it naively.
name: table7_7_config1
tag_map: ../../tags/default.yaml
seed: 11
physics: {step: 0.005, gravity: 9.81}
floor: {size: [12, 8]}
walls:
  - {name: wall_s, from: [-5.9, -3.9], to: [5.9, -3.9]}
  - {name: wall_n, from: [-5.9, 3.9], to: [5.9, 3.9]}
  - {name: wall_w, from: [-5.9, -3.9], to: [-5.9, 3.9]}
  - {name: wall_e, from: [5.9, -3.9], to: [5.9, 3.9]}
obstacles:
  - {name: pillar1, shape: cylinder, radius: 0.25, height: 0.8, pose: {x: -1.0, y: -0.8}}
  - {name: pillar2, shape: cylinder, radius: 0.25, height: 0.8, pose: {x: 1.5, y: 0.4}}
  - {name: crate3, size: [0.5, 0.5, 0.8], pose: {x: 3.0, y: -0.6, yaw_deg: 0}}
markers:
  - name: target1
    kind: target
    size: [0.32, 0.32, 0.6]
    pose: {x: -3.0, y: 0.0, yaw_deg: 0}
    tags: {front: 216, back: 217, left: 218, right: 219}
    path:
      start_s: 4.0
      waypoints:
        - {x: -1.0, y: 0.0, speed: 0.25}
        - {x: 0.5, y: 1.2, speed: 0.25}
        - {x: 2.5, y: 1.2, speed: 0.25}
        - {x: 4.0, y: 0.0, speed: 0.25}
robots:
  - id: r1
    pose: {x: -4.5, y: 0.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.42}, noise: 2.0,
               fiducial_range: 5.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
