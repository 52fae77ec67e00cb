# seed 000 section 4.2.2, case 1-2: VMS without virtual fixture, virtual obstacles drawn (near site)
name: vms_1-2
description: "seed 000 positioning task, case 1-2: VMS without virtual fixture, virtual obstacles drawn (near site)"
robot: rv2a
scene: models/scenes/rv2a_positioning.xml
seed: 1
controller:
  mode: stream            # the robot takes the commander's stream each cycle (real-time external control)
duration_s: 60
link:
  delay_s: 0         # near site
  timeout_s: 0.5     # the robot stops if the commander falls silent
operator:
  model: vms_human
  subjects: config/subjects_seed000.yaml
  subject: 2          # Table 4.2 subject C (experienced); the experiment sets it per subject
  subject_seed: 1
  obstacles_drawn: true
plugins:
  - type: vms
    # section 2.2: the virtual robot takes the measured theta every cycle (the controller's command
    # value, as an MXT answer's JOINT data brings it; docs/SEED000.md D15)
    feedback: measured
    measured_from: command
    fixture: off
  - type: vms_task_monitor
    name: task
