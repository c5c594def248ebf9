# A navigation mission with a precedence order: the scout goes to the door first, then two
# followers go through it; the last task is tracking, whose success depends strongly on the
# coalition quality (F of Sec. 6.1.1).
tasks:
  - id: scout_door
    type: goto
    ms_class: goto-global
    reward: 80.0
    goal: [5.0, 0.0]
    target: door
  - id: follower_a
    type: goto
    ms_class: goto-relative
    reward: 120.0
    goal: [9.0, 1.5]
    target: goal
    dependencies: [scout_door]
  - id: follower_b
    type: goto
    ms_class: goto-relative
    reward: 120.0
    goal: [9.0, -1.5]
    target: goal
    dependencies: [scout_door]
  - id: track_box
    type: track
    ms_class: maintain-formation
    reward: 150.0
    goal: [12.0, 0.0]
    target: box1
    dependencies: [follower_a, follower_b]
