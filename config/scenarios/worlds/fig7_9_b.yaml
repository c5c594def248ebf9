# Fig. 7.9 (b) of Zhang 2012 with one pusher: a view blocker (1 m tall, taller than every camera)
# stands between the box's goal and the goal marker, so the pusher R (r1) cannot see the marker
# at any point of its push; robot L (r2, localising, no task) stands to the side and sees the
# marker past the blocker. The marker is 3 m beyond the box's goal (goal_clearance 3.0), so the
# blocker is not in the box's way. Robots localise (GPS), as in the dissertation's physical runs.
name: fig7_9_b
tag_map: ../../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [10, 6]}
walls:
  - {name: wall_s, from: [-4.8, -2.8], to: [4.8, -2.8]}
  - {name: wall_n, from: [-4.8, 2.8], to: [4.8, 2.8]}
  - {name: wall_w, from: [-4.8, -2.8], to: [-4.8, 2.8]}
  - {name: wall_e, from: [4.8, -2.8], to: [4.8, 2.8]}
obstacles:
  - {name: blocker, size: [0.3, 0.8, 1.0], pose: {x: -2.6, y: 0.0, yaw_deg: 0}, color: [0.3, 0.3, 0.3]}
markers:
  - {name: goal_r, kind: goal, size: [0.32, 0.32, 0.8], pose: {x: -4.0, y: 0.0, yaw_deg: 0},
     tags: {front: 204, back: 205, left: 206, right: 207}}
boxes:
  - {name: box1, size: [0.6, 0.6, 0.3], mass: 4, friction: 0.4,
     pose: {x: 0.0, y: 0.0, yaw_deg: 0}, tags: {front: 100, back: 101, left: 102, right: 103}}
robots:
  - id: r1
    pose: {x: 1.9, y: 0.3, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors: &pusher_sensors
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.42}, noise: 2.0,
               fiducial_range: 6.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.05, rate: 5}
      bumper: {rate: 10}
  - id: r2
    pose: {x: -0.5, y: 1.8, yaw_deg: -153}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors: *pusher_sensors
