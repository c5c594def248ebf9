name: bad_physics_step
tag_map: ../../../config/tags/default.yaml
physics:
  step: 0.1
robots:
  - id: r1
    pose: {x: 0, y: 0}
