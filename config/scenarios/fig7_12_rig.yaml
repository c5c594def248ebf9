# Fig. 7.12 with a fiducial rig of three 70 degree cameras on r2, r3 and r4 (190 degrees; the
# dissertation's sensor saw 180 degrees): otherwise config/scenarios/fig7_12.yaml.
# Fig. 7.12 of Zhang 2012: four robots keep a diamond formation with a leader-reference strategy
# while r1 (position 1, GPS) drives to its goal; r2, r3 (positions 2, 3) and r4 (position 4)
# maintain their places relative to r1 from their own fiducial sightings of r1 (140 degree
# cameras, config/robots/follower_rig190.yaml). The fiducial camera of r2 stops at 20 s and that of
# r3 at 35 s (the dissertation: 75 s and 125 s of a longer run); each must relax its constraint
# (Alg. 6/7) to a coalition with r4, which sees r1 and the failed robot and sends both relative
# positions (RPS F_R(X,Z) + F_R(Y,Z) => F_R(X,Y)).
name: fig7_12_rig
world: ../worlds/fig7_12_diamond_rig.yaml
lcm_port: 7841
timeout_s: 90
robots:
  - id: r1
    config: ../robots/leader.yaml
    start_yaw_deg: 0
    v_max: 0.15  # slower than the followers (0.3 m/s), so that they can keep their places
    task: {id: t_r1, ms_class: goto-global, goal: [2.0, 0.0]}
  - id: r2
    config: ../robots/follower_rig190.yaml
    task: {id: t_r2, ms_class: maintain-formation, reference: r1, offset: [-1.1, 0.65]}
  - id: r3
    config: ../robots/follower_rig190.yaml
    task: {id: t_r3, ms_class: maintain-formation, reference: r1, offset: [-1.1, -0.65]}
  - id: r4
    config: ../robots/follower_rig190.yaml
    task: {id: t_r4, ms_class: maintain-formation, reference: r1, offset: [-1.9, 0.0]}
events:
  - {at_s: 20, action: fault, robot: r2, sensor: camera, mode: stop}
  - {at_s: 35, action: fault, robot: r3, sensor: camera, mode: stop}
