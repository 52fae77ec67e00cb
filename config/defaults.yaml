# teletwin defaults. A scenario file overrides any of these keys; --set overrides both.
physics:
  timestep_s: 0.001        # the base tick of the multi-rate loop
duration_s: 30             # simulated-time limit of a trial
robot_cycle_s: 0.008       # the robot controller's command cycle of an arm without a robot module
                           # (an imported one); a known arm's is its module's (src/robots/<id>)
link:                      # the master-to-robot link (near site: all zero)
  delay_s: 0
  jitter_s: 0
  loss: 0
  timeout_s: 0             # robot-side command watchdog; 0 = off
log:
  trajectory_rate_hz: 100

# per-robot defaults, applied before the scenario file
robots:
  rv2a:
    # the CR1 controller's ~7.1 ms cycle (src/robots/rv2a) is no whole number of 1 ms ticks,
    # so the RV-2A scenes tick at 0.355 ms (20 ticks per cycle)
    physics:
      timestep_s: 0.000355
  ur5: {}   # UR CB-series controller: 8 ms (src/robots/ur5)
  kr6: {}   # KUKA KR C4 RSI: 4 ms interpolation cycle (src/robots/kr6)
