# seed 000 section 4.2.2, case 1-5: keyboard (near site)
name: vms_1-5
description: "seed 000 positioning task, case 1-5: keyboard (near site)"
robot: rv2a
scene: models/scenes/rv2a_positioning.xml
seed: 1
controller:
  mode: stream            # the robot takes the commander's stream each cycle (real-time external control)
duration_s: 120
link:
  delay_s: 0         # near site
  timeout_s: 0.5     # the robot stops if the commander falls silent
plugins:
  - type: vms_jog
    name: jog
    device: keyboard
    subjects: config/subjects_seed000.yaml
    subject: 2        # Table 4.2 subject C; the experiment sets it per subject
    subject_seed: 1
  - type: vms_task_monitor
    name: task
