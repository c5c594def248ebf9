# Which AprilTag (tag36h11) belongs to which entity. Shared by every world in config/worlds
# (the world loader checks that each tag sits on the entity named here) and read by the agent
# side to name what the fiducial EPS sees.
family: tag36h11
size: 0.2   # edge of the black square, metres; printed with a white border and quiet zone
tags:
  # robot r1: front, back, left, right
  - {id: 0, entity: r1}
  - {id: 1, entity: r1}
  - {id: 2, entity: r1}
  - {id: 3, entity: r1}
  # robot r2: front, back, left, right
  - {id: 4, entity: r2}
  - {id: 5, entity: r2}
  - {id: 6, entity: r2}
  - {id: 7, entity: r2}
  # robot r3: front, back, left, right
  - {id: 8, entity: r3}
  - {id: 9, entity: r3}
  - {id: 10, entity: r3}
  - {id: 11, entity: r3}
  # robot r4: front, back, left, right
  - {id: 12, entity: r4}
  - {id: 13, entity: r4}
  - {id: 14, entity: r4}
  - {id: 15, entity: r4}
  # robot r5: front, back, left, right
  - {id: 16, entity: r5}
  - {id: 17, entity: r5}
  - {id: 18, entity: r5}
  - {id: 19, entity: r5}
  # robot r6: front, back, left, right
  - {id: 20, entity: r6}
  - {id: 21, entity: r6}
  - {id: 22, entity: r6}
  - {id: 23, entity: r6}
  # robot r7: front, back, left, right
  - {id: 24, entity: r7}
  - {id: 25, entity: r7}
  - {id: 26, entity: r7}
  - {id: 27, entity: r7}
  # robot r8: front, back, left, right
  - {id: 28, entity: r8}
  - {id: 29, entity: r8}
  - {id: 30, entity: r8}
  - {id: 31, entity: r8}
  # robot r9: front, back, left, right
  - {id: 32, entity: r9}
  - {id: 33, entity: r9}
  - {id: 34, entity: r9}
  - {id: 35, entity: r9}
  # robot r10: front, back, left, right
  - {id: 36, entity: r10}
  - {id: 37, entity: r10}
  - {id: 38, entity: r10}
  - {id: 39, entity: r10}
  # robot r11: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 40, entity: r11}
  - {id: 41, entity: r11}
  - {id: 42, entity: r11}
  - {id: 43, entity: r11}
  # robot r12: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 44, entity: r12}
  - {id: 45, entity: r12}
  - {id: 46, entity: r12}
  - {id: 47, entity: r12}
  # robot r13: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 48, entity: r13}
  - {id: 49, entity: r13}
  - {id: 50, entity: r13}
  - {id: 51, entity: r13}
  # robot r14: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 52, entity: r14}
  - {id: 53, entity: r14}
  - {id: 54, entity: r14}
  - {id: 55, entity: r14}
  # robot r15: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 56, entity: r15}
  - {id: 57, entity: r15}
  - {id: 58, entity: r15}
  - {id: 59, entity: r15}
  # robot r16: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 60, entity: r16}
  - {id: 61, entity: r16}
  - {id: 62, entity: r16}
  - {id: 63, entity: r16}
  # robot r17: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 64, entity: r17}
  - {id: 65, entity: r17}
  - {id: 66, entity: r17}
  - {id: 67, entity: r17}
  # robot r18: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 68, entity: r18}
  - {id: 69, entity: r18}
  - {id: 70, entity: r18}
  - {id: 71, entity: r18}
  # robot r19: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 72, entity: r19}
  - {id: 73, entity: r19}
  - {id: 74, entity: r19}
  - {id: 75, entity: r19}
  # robot r20: front, back, left, right (the 20-robot simulator benchmark, twenty_robots.yaml)
  - {id: 76, entity: r20}
  - {id: 77, entity: r20}
  - {id: 78, entity: r20}
  - {id: 79, entity: r20}
  # pushable boxes: front, back, left, right
  - {id: 100, entity: box1}
  - {id: 101, entity: box1}
  - {id: 102, entity: box1}
  - {id: 103, entity: box1}
  - {id: 104, entity: box2}
  - {id: 105, entity: box2}
  - {id: 106, entity: box2}
  - {id: 107, entity: box2}
  - {id: 108, entity: box3}
  - {id: 109, entity: box3}
  - {id: 110, entity: box3}
  - {id: 111, entity: box3}
  - {id: 112, entity: box4}
  - {id: 113, entity: box4}
  - {id: 114, entity: box4}
  - {id: 115, entity: box4}
  # goal markers and targets: front, back, left, right
  - {id: 200, entity: goal}
  - {id: 201, entity: goal}
  - {id: 202, entity: goal}
  - {id: 203, entity: goal}
  - {id: 204, entity: goal_r}
  - {id: 205, entity: goal_r}
  - {id: 206, entity: goal_r}
  - {id: 207, entity: goal_r}
  - {id: 208, entity: goal_g}
  - {id: 209, entity: goal_g}
  - {id: 210, entity: goal_g}
  - {id: 211, entity: goal_g}
  - {id: 212, entity: goal_y}
  - {id: 213, entity: goal_y}
  - {id: 214, entity: goal_y}
  - {id: 215, entity: goal_y}
  - {id: 216, entity: target1}
  - {id: 217, entity: target1}
  - {id: 218, entity: target1}
  - {id: 219, entity: target1}
  - {id: 220, entity: target2}
  - {id: 221, entity: target2}
  - {id: 222, entity: target2}
  - {id: 223, entity: target2}
