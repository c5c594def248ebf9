name: bad_rig_both
tag_map: ../../../config/tags/default.yaml
robots:
  - id: r1
    pose: {x: 0, y: 0}
    size: [0.44, 0.38, 0.35]
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10}
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {yaw_deg: 60}}
