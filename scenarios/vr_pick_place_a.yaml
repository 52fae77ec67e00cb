# seed 003 task (a): simple grasping: the cube into the transparent box, by a simulated VR operator through eq. 7 and the UR movel emulation
robot: ur5
scene: models/scenes/ur5_pick_place_a.xml
description: "seed 003 task (a): simple grasping: the cube into the transparent box"
default: true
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
    task: a
log:
  trajectory_rate_hz: 50
video:                      # `teletwin suite` renders this trial: the seed's side and top cameras
  in_suite: true
  cameras: [side, top]
  size: [640, 480]
  fps: 30
