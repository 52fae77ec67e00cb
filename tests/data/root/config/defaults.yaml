physics:
  timestep_s: 0.001
duration_s: 10
robot_cycle_s: 0.008
link:
  delay_s: 0
  jitter_s: 0
  loss: 0
  timeout_s: 0
log:
  trajectory_rate_hz: 50
robots:
  testarm:
    robot_cycle_s: 0.004
