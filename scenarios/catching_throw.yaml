# Seed 002: one throw by the simulated user at the KR6 in the room of section 3.1. The user picks
# the ball up from the floor with one hand and throws it toward a target drawn from a box around
# the robot (operator.seed); `teletwin experiment catching` runs this with both ball modes.
# Coordinates of the operator's keys are in the seed frame (site seed_frame: origin at the middle
# of the floor, X right, Y up, Z toward the user; the robot stands at (0, 0, -2)).
description: seed 002 - a thrown ball, caught by the KR6 if it can be
robot: kr6
scene: models/scenes/kr6_catching.xml
controller:
  mode: stream
duration_s: 12
log:
  trajectory_rate_hz: 50
operator:
  model: thrower
  hand: random
plugins:
  - type: ball_catching
    name: catching
    mode: physical
