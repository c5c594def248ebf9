name: bad_target_off_floor
tag_map: ../../../config/tags/default.yaml
floor: {size: [8, 8]}
markers:
  - name: target1
    kind: target
    size: [0.32, 0.32, 0.6]
    pose: {x: 0, y: 0}
    tags: {front: 216, back: 217, left: 218, right: 219}
    path:
      waypoints:
        - {x: 2.0, y: 0.0, speed: 0.2}
        - {x: 3.9, y: 1.0, speed: 0.2}
robots:
  - id: r1
    pose: {x: -2, y: 0}
    size: [0.44, 0.38, 0.35]
