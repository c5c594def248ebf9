# Small world for the sim_ode rig rostest (test/sim/rostest/sim_rig_rostest_node.cpp): r1 carries
# a rig of three 60 degree cameras at yaw -60, 0 and +60 (topics camera_0..camera_2); r2 stands
# 2 m away, 75 degrees to r1's left, its front tag facing r1.
name: rostest_rig
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [10, 10]}
robots:
  - id: r1
    pose: {x: 0.0, y: 0.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    tags: {front: 0, back: 1, left: 2, right: 3}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, mount: {x: 0.15, z: 0.12}}
  - id: r2
    pose: {x: 0.575, y: 2.145, yaw_deg: 255}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}}
