name: bad_fault
tag_map: ../../../config/tags/default.yaml
robots:
  - id: r1
    pose: {x: 0, y: 0}
    size: [0.44, 0.38, 0.35]
faults:
  - {time: 3, robot: r1, sensor: camera, mode: stop}
