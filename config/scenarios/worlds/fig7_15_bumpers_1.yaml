# Fig. 7.15 of Zhang 2012, push-box-in-line with 1 bumper(s): two robots behind a long box (0.4 x 1.2
# m, 6 kg, floor friction 0.4), one at each end of its back face, are to push it 4 m along +x.
# Both localise (GPS). The box carries AprilTags on its faces (the back one is what the pushers
# see at the start, over 0.7 m away: closer, a tag is below the camera's view).
name: fig7_15_bumpers_1
tag_map: ../../tags/default.yaml
seed: 15
physics: {step: 0.005, gravity: 9.81}
floor: {size: [14, 6]}
walls:
  - {name: wall_s, from: [-6.5, -2.5], to: [6.5, -2.5]}
  - {name: wall_n, from: [-6.5, 2.5], to: [6.5, 2.5]}
  - {name: wall_w, from: [-6.5, -2.5], to: [-6.5, 2.5]}
  - {name: wall_e, from: [6.5, -2.5], to: [6.5, 2.5]}
boxes:
  - {name: box1, size: [0.4, 1.2, 0.3], mass: 6, friction: 0.4,
     pose: {x: -2.0, y: 0.0, yaw_deg: 0}, tags: {front: 100, back: 101, left: 102, right: 103}}
robots:
  - id: r1
    pose: {x: -3.3, y: 0.35, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.42}, noise: 2.0,
               fiducial_range: 6.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.05, rate: 5}
      bumper: {rate: 10}
  - id: r2
    pose: {x: -3.3, y: -0.35, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.42}, noise: 2.0,
               fiducial_range: 6.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.05, rate: 5}
      
