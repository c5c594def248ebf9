# Physical markers of the push-box-in-line worlds (config/scenarios/worlds/fig7_15_*.yaml): the two
# pushers and the long box, with their footprints [length, width] in metres. The box's footprint is
# its geometry F_O(box) for the box EPS (laser scan matching) and the third RPS of Table 7.6.
bodies:
  - {entity: r1, size: [0.44, 0.38], tags: {front: 0, back: 1, left: 2, right: 3}}
  - {entity: r2, size: [0.44, 0.38], tags: {front: 4, back: 5, left: 6, right: 7}}
  - {entity: r3, size: [0.44, 0.38], tags: {front: 8, back: 9, left: 10, right: 11}}
  - {entity: box1, size: [0.4, 1.2], tags: {front: 100, back: 101, left: 102, right: 103}}
