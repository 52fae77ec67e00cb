# Seed 002: a launcher (an external force on the ball) throws it through a point in front of the
# KR6 that it can reach in time, at the first cycle (a free ball, state 0); no operator. The robot leaves its waiting state on the push
# (Fig. 4), plans the interception and catches the ball, holds it for hold_s, drops it, and the
# trial ends when the ball is at rest. Seed frame coordinates (see catching_throw.yaml).
description: seed 002 - a launched ball through the KR6's workspace is caught
default: true
robot: kr6
scene: models/scenes/kr6_catching.xml
controller:
  mode: stream
duration_s: 8
log:
  trajectory_rate_hz: 50
plugins:
  - type: ball_catching
    name: catching
    mode: physical
    hold_s: 0.5
    launch:
      at_s: 0
      position_seed_m: [0.2, 1.5, 1.5]
      # through (0.1, 0.6, -1.3) after 0.9 s: v = (p - p0 - g T^2 / 2) / T
      velocity_seed_m_s: [-0.1111111111111111, 3.4145, -3.111111111111111]
checks:
  catching.caught: {min: 1}
video:
  cameras: [user]
  size: [480, 360]
  in_suite: true
