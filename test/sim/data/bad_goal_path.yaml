name: bad_goal_path
tag_map: ../../../config/tags/default.yaml
markers:
  - name: goal
    kind: goal
    size: [0.32, 0.32, 0.6]
    pose: {x: 0, y: 0}
    tags: {front: 200}
    path:
      waypoints:
        - {x: 2.0, y: 0.0, speed: 0.2}
robots:
  - id: r1
    pose: {x: -2, y: 0}
    size: [0.44, 0.38, 0.35]
