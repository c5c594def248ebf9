name: bad_rig_empty
tag_map: ../../../config/tags/default.yaml
robots:
  - id: r1
    pose: {x: 0, y: 0}
    size: [0.44, 0.38, 0.35]
    sensors:
      cameras: []
