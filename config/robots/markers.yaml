# Physical fiducial markers of the team: which tag is on which face of which body, and the
# body footprint [length, width] in metres. The agents use it to turn a tag pose into the pose of
# the body carrying it (robots: front, back, left, right as in config/tags/default.yaml).
bodies:
  - {entity: r1, size: [0.44, 0.38], tags: {front: 0, back: 1, left: 2, right: 3}}
  - {entity: r2, size: [0.44, 0.38], tags: {front: 4, back: 5, left: 6, right: 7}}
  - {entity: r3, size: [0.44, 0.38], tags: {front: 8, back: 9, left: 10, right: 11}}
  - {entity: r4, size: [0.44, 0.38], tags: {front: 12, back: 13, left: 14, right: 15}}
  - {entity: r5, size: [0.44, 0.38], tags: {front: 16, back: 17, left: 18, right: 19}}
  - {entity: r6, size: [0.44, 0.38], tags: {front: 20, back: 21, left: 22, right: 23}}
  - {entity: r7, size: [0.44, 0.38], tags: {front: 24, back: 25, left: 26, right: 27}}
  - {entity: r8, size: [0.44, 0.38], tags: {front: 28, back: 29, left: 30, right: 31}}
  - {entity: r9, size: [0.44, 0.38], tags: {front: 32, back: 33, left: 34, right: 35}}
  - {entity: r10, size: [0.44, 0.38], tags: {front: 36, back: 37, left: 38, right: 39}}
  - {entity: goal, size: [0.32, 0.32], tags: {front: 200, back: 201, left: 202, right: 203}}
  - {entity: goal_r, size: [0.32, 0.32], tags: {front: 204, back: 205, left: 206, right: 207}}
  - {entity: goal_g, size: [0.32, 0.32], tags: {front: 208, back: 209, left: 210, right: 211}}
  - {entity: goal_y, size: [0.32, 0.32], tags: {front: 212, back: 213, left: 214, right: 215}}
  - {entity: target1, size: [0.32, 0.32], tags: {front: 216, back: 217, left: 218, right: 219}}
  - {entity: target2, size: [0.32, 0.32], tags: {front: 220, back: 221, left: 222, right: 223}}
