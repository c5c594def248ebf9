# Fig. 7.13 of Zhang 2012: three robots navigate to one goal; only r1 (in front) has GPS. The
# corridor narrows between two obstacles.
name: corridor
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [16, 6]}
walls:
  - {name: wall_s, from: [-7.5, -2.5], to: [7.5, -2.5]}
  - {name: wall_n, from: [-7.5, 2.5], to: [7.5, 2.5]}
  - {name: wall_w, from: [-7.5, -2.5], to: [-7.5, 2.5]}
  - {name: wall_e, from: [7.5, -2.5], to: [7.5, 2.5]}
obstacles:
  - {name: narrow_n, shape: box, size: [1.5, 1.2, 0.5], pose: {x: 1.0, y: 1.7}}
  - {name: narrow_s, shape: box, size: [1.5, 1.2, 0.5], pose: {x: 1.0, y: -1.7}}
  - {name: pillar, shape: cylinder, radius: 0.2, height: 0.6, pose: {x: -1.5, y: 1.6}}
markers:
  - {name: goal, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: 6.5, y: 0.0},
     tags: {front: 200, back: 201, left: 202, right: 203}}
robots:
  - id: r1
    pose: {x: -4.0, y: 0.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r2
    pose: {x: -5.2, y: 0.7, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r3
    pose: {x: -5.2, y: -0.7, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.8, 0.1]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
