name: bad_syntax
tag_map: ../../../config/tags/default.yaml
robots:
  - id: r1
    pose: {x: 0, y: 0
