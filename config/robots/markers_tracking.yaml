# Physical markers of the tracking worlds (config/scenarios/worlds/table7_7_config*.yaml): the
# tracker and the moving target, with their footprints [length, width] in metres.
bodies:
  - {entity: r1, size: [0.44, 0.38], tags: {front: 0, back: 1, left: 2, right: 3}}
  - {entity: target1, size: [0.32, 0.32], tags: {front: 216, back: 217, left: 218, right: 219}}
