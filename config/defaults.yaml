# teletwin defaults. A scenario file overrides any of these keys; --set overrides both.
physics:
  timestep_s: 0.001        # the base tick of the multi-rate loop
duration_s: 30             # simulated-time limit of a trial
robot_cycle_s: 0.008       # the robot controller's command cycle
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
    # Mitsubishi CR1 controller: external control packets every ~7.1 ms (seed 000 section 3.3,
    # seed 001: ~141 Hz). 7.1 ms is no whole number of 1 ms ticks, so the RV-2A scenes tick at
    # 0.355 ms (20 ticks per cycle); seed 001 scenarios with 1 kHz haptics use 0.1 ms.
    robot_cycle_s: 0.0071
    physics:
      timestep_s: 0.000355
  ur5:
    # UR CB-series controller: 125 Hz real-time interface
    robot_cycle_s: 0.008
  kr6:
    # KUKA KR C4 RSI: 4 ms interpolation cycle (seed 002 loop rate is set by its scenarios)
    robot_cycle_s: 0.004
