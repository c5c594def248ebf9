# robot_agent node, iq_run, iq_replay (filled in by issue 5)
