# seed 000 section 4.2.2, case 2-3: keyboard (remote site)
name: vms_2-3
description: "seed 000 positioning task, case 2-3: keyboard (remote site)"
robot: rv2a
scene: models/scenes/rv2a_positioning.xml
seed: 1
controller:
  mode: stream            # the robot takes the commander's stream each cycle (real-time external control)
duration_s: 120
link:
  # the remote site's network (one way): section 3.4's link answers "at each motion control
  # cycle" and section 2.2's master updates "in the next control cycle", so the round trip fits
  # in one 7.1 ms cycle (a LAN; the thesis gives no figures). Longer delays: docs/SEED000.md D15.
  delay_s: 0.001
  jitter_s: 0.0005
  loss: 0
  timeout_s: 0.5     # the robot stops if the commander falls silent
plugins:
  - type: vms_jog
    name: jog
    device: keyboard
    # the jog constants (none is in the thesis; docs/SEED000.md "Jog constants" halves and doubles each):
    jog_speed_m_s: 0.10        # jog speed: a MELFA teach box's XYZ jog at a mid override (chosen; 10 cm/s)
    fine_speed_m_s: 0.02       # fine jog for the last centimetres (chosen: a fifth of the jog speed)
    fine_distance_m: 0.03      # below this remaining distance the subject jogs fine (chosen: 1.5 ball diameters)
    target_tolerance_m: 0.008  # per-axis aim at a ball centre (chosen: well inside the 2 cm ball the monitor counts)
    via_tolerance_m: 0.03      # per-axis aim at a via point above the obstacles (chosen)
    still_speed_m_s: 0.004     # the subject judges a position once the tip looks still (chosen)
    strategy: xyz              # XYZ jog only; joint_swing: J1 joint jog over the obstacles (D19)
    # joint_speed_deg_s: the default 0.2094 rad/s (12 deg/s, chosen: the XYZ jog speed at the balls' 0.5 m radius)
    ang_speed_deg_s: 10        # A/B/C orientation jog of a real keyboard (chosen: 1.5 cm/s at the 88 mm tcp lever, about the fine jog)
    subjects: config/subjects_seed000.yaml
    subject: 2        # Table 4.2 subject C; the experiment sets it per subject
    subject_seed: 1
  - type: vms_task_monitor
    name: task
