# config/worlds/fig7_34.yaml without r5: the lost follower r2 has no potential leader within reach
# of its camera (r4 and r6 stay more than 4 m away). From Fig. 7.34 of Zhang 2012 (Sec. 7.5.3): three followers without localisation (r1, r2, r3) and three
# leaders that localise with GPS (r4, r5, r6). r1 sees r4 ahead and r3 sees r6 ahead; r2 (the
# "bottom follower") faces east and sees nobody: its potential leader r5 stands 1.5 m behind it,
# facing west (away from r2), so neither sees the other and r2 has no executable coalition.
name: fig7_34_no_leader
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [20, 14]}
walls:
  - {name: wall_s, from: [-9.5, -6.5], to: [9.5, -6.5]}
  - {name: wall_n, from: [-9.5, 6.5], to: [9.5, 6.5]}
  - {name: wall_w, from: [-9.5, -6.5], to: [-9.5, 6.5]}
  - {name: wall_e, from: [9.5, -6.5], to: [9.5, 6.5]}
robots:
  - id: r1
    pose: {x: -7.0, y: 4.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r2
    pose: {x: 0.0, y: -3.0, yaw_deg: 0}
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
    pose: {x: 7.0, y: 4.0, yaw_deg: 180}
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
  - id: r4
    pose: {x: -5.5, y: 4.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 12, back: 13, left: 14, right: 15}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r6
    pose: {x: 5.5, y: 4.0, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.5, 0.2, 0.6]
    tags: {front: 20, back: 21, left: 22, right: 23}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
