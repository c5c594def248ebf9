name: bad_out_of_range
tag_map: ../../../config/tags/default.yaml
physics: {step: 0.01}
robots:
  - id: r1
    pose: {x: 0, y: 0}
    size: [0.44, 0.38, 0.35]
    color: [0.2, 1.5, 0.2]
