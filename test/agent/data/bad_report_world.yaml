# A world with a YAML syntax error: the flow map of line 4 is not closed (iq_replay_rejects_bad_world).
name: bad_report
walls:
  - {name: wall_n, from: [-3, 2], to: [3, 2]
robots: []
