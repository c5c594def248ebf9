# Fig. 7.9 (b) of Zhang 2012, one pusher: the pusher R (r1, GPS, camera, laser, bumper) cannot
# see the goal marker (a view blocker); robot L (r2, GPS, camera) sees it. The goal is not known
# a priori (the dissertation's physical runs: "the only information that is unavailable is
# F_G(goal)"): r1's F_R(goal, local) comes through L (Fig. 7.10 b: R gets the goal from L). The
# dissertation's L also pushes; here it only helps (one pusher per figure). The box is to stop
# 3.0 m short of the marker, on the line from the box: at (-1.0, 0).
# GPS robots: start_yaw_deg is their heading prior (robot_agent --start-yaw-deg), refined
# from the GPS track; a robot that stands still keeps it.
name: fig7_9_b
world: worlds/fig7_9_b.yaml
lcm_port: 8020
ros_port: 12020
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher_gps.yaml
    start_yaw_deg: 180
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-4.0, 0.0], goal_entity: goal_r,
           goal_clearance: 3.0}
  - {id: r2, config: ../robots/box_helper_gps.yaml, start_yaw_deg: -153}
