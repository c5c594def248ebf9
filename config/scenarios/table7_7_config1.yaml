# Table 7.7 of Zhang 2012, initial configuration 1 (the target goes ahead, rises to the left past a pillar and comes down past a box): r1 tracks target1
# with the `track` MS class. `iq_run --tracker iq` (the default) executes Algorithm 4's command
# continuously; `--tracker vfh` is the VFH baseline (Borenstein & Koren 1991). Both go to where
# they last saw the target when it is out of view. docs/results/tracking.md.
name: table7_7_config1
world: worlds/table7_7_config1.yaml
lcm_port: 7941
ros_port: 11441
timeout_s: 48
robots:
  - id: r1
    config: ../robots/tracker.yaml
    task: {id: t_track, ms_class: track, target: target1}
