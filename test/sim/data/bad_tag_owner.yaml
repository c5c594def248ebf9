name: bad_tag_owner
tag_map: ../../../config/tags/default.yaml
robots:
  - id: r1
    pose: {x: 0, y: 0}
    size: [0.44, 0.38, 0.35]
    tags: {front: 0}
  - id: r2
    pose: {x: 2, y: 0}
    size: [0.44, 0.38, 0.35]
    tags: {front: 1}
