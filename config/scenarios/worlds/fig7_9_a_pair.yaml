# Fig. 7.9 (a) of Zhang 2012 with both pushers, L and R: the goal marker visible to both over a
# wide box (box3, 0.4 x 1.2 x 0.3 m, 6 kg), the robots behind its long face, a place each.
name: fig7_9_a_pair
tag_map: ../../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [10, 6]}
walls:
  - {name: wall_s, from: [-4.5, -2.5], to: [4.5, -2.5]}
  - {name: wall_n, from: [-4.5, 2.5], to: [4.5, 2.5]}
  - {name: wall_w, from: [-4.5, -2.5], to: [-4.5, 2.5]}
  - {name: wall_e, from: [4.5, -2.5], to: [4.5, 2.5]}
markers:
  - {name: goal, kind: goal, size: [0.32, 0.32, 0.8], pose: {x: -2.2, y: 0.0, yaw_deg: 0},
     tags: {front: 200, back: 201, left: 202, right: 203}}
boxes:
  - {name: box3, size: [0.4, 1.2, 0.3], mass: 6, friction: 0.4,
     pose: {x: 0.0, y: 0.0, yaw_deg: 0}, tags: {front: 108, back: 109, left: 110, right: 111}}
robots:
  - id: r1
    pose: {x: 1.3, y: 0.35, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.42}, noise: 2.0,
               fiducial_range: 6.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r2
    pose: {x: 1.3, y: -0.35, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.42}, noise: 2.0,
               fiducial_range: 6.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
