# Table 7.7 of Zhang 2012, initial configuration 5 (the target goes ahead, turns up and comes back towards the start along the top): r1 tracks target1
# with the `track` MS class. `iq_run --tracker iq` (the default) executes Algorithm 4's command
# continuously; `--tracker vfh` is the VFH baseline (Borenstein & Koren 1991). Both go to where
# they last saw the target when it is out of view. docs/results/tracking.md.
name: table7_7_config5
world: worlds/table7_7_config5.yaml
lcm_port: 7945
ros_port: 11445
timeout_s: 47
robots:
  - id: r1
    config: ../robots/tracker.yaml
    task: {id: t_track, ms_class: track, target: target1}
