name: bad_overlap
tag_map: ../../../config/tags/default.yaml
boxes:
  - {name: box1, size: [0.5, 0.5, 0.4], mass: 3, pose: {x: 0.3, y: 0.1}}
robots:
  - id: r1
    pose: {x: 0, y: 0}
    size: [0.44, 0.38, 0.35]
