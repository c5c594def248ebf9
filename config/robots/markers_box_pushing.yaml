# Physical markers of the box-pushing worlds (config/scenarios/worlds/fig7_9_*.yaml): the robots,
# the goal marker and the boxes, with their footprints [length, width] in metres. A box's
# footprint is its geometry F_O(box) for the box EPS (laser scan matching) and the pusher.
bodies:
  - {entity: r1, size: [0.44, 0.38], height: 0.35, tags: {front: 0, back: 1, left: 2, right: 3}}
  - {entity: r2, size: [0.44, 0.38], height: 0.35, tags: {front: 4, back: 5, left: 6, right: 7}}
  - {entity: r3, size: [0.44, 0.38], height: 0.35, tags: {front: 8, back: 9, left: 10, right: 11}}
  - {entity: r4, size: [0.44, 0.38], height: 0.35, tags: {front: 12, back: 13, left: 14, right: 15}}
  - {entity: goal, size: [0.32, 0.32], tags: {front: 200, back: 201, left: 202, right: 203}}
  # The goal marker of the worlds with teammates (fig7_9_b-d, fig7_17_c): a name of its own, not the
  # placeholder `goal` (a robot without a task would take its sighting of `goal` for its own goal).
  - {entity: goal_r, size: [0.32, 0.32], tags: {front: 204, back: 205, left: 206, right: 207}}
  - {entity: box1, size: [0.6, 0.6], height: 0.3, tags: {front: 100, back: 101, left: 102, right: 103}}
  # The wide box of two pushers (fig7_9_a_pair): a place for each on its long face.
  - {entity: box3, size: [0.4, 1.2], height: 0.3, tags: {front: 108, back: 109, left: 110, right: 111}}
