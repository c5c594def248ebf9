# Table 7.7 of Zhang 2012, initial configuration 2 (the target starts to the lower left and climbs diagonally between three pillars): r1 tracks target1
# with the `track` MS class. `iq_run --tracker iq` (the default) executes Algorithm 4's command
# continuously; `--tracker vfh` is the VFH baseline (Borenstein & Koren 1991). Both go to where
# they last saw the target when it is out of view. docs/results/tracking.md.
name: table7_7_config2
world: worlds/table7_7_config2.yaml
lcm_port: 7942
ros_port: 11442
timeout_s: 49
robots:
  - id: r1
    config: ../robots/tracker.yaml
    task: {id: t_track, ms_class: track, target: target1}
