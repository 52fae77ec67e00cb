# seed 003 task (c): stacking: the cube onto the other cube (1 cm, 10 deg), by a simulated VR operator through eq. 7 and the UR movel emulation
robot: ur5
scene: models/scenes/ur5_pick_place_c.xml
description: "seed 003 task (c): stacking: the cube onto the other cube (1 cm, 10 deg)"

seed: 1
controller:
  mode: stream            # the robot takes the commander's stream each cycle (real-time external control)
duration_s: 45
operator:
  model: vr_operator
  subject: 0
plugins:
  - type: vr_teleop
    name: teleop
  - type: pick_place_monitor
    name: task
    task: c
log:
  trajectory_rate_hz: 50
