# seed 001 section 4, mode S-NA (with virtual spring, no virtual tools): a simulated subject pours the 11 mL of tube A into
# tube B with the Phantom Omni through the haptic virtual linkage (docs/SEED001.md)
robot: rv2a
scene: models/scenes/rv2a_pouring.xml
description: "seed 001 pouring task, mode S-NA: with virtual spring, no virtual tools"
seed: 1
physics:
  timestep_s: 0.0005      # decision D10: haptics 1 kHz = 2 ticks, the robot cycle 7.0 ms = 14 ticks
robot_cycle_s: 0.007      # the RV-2A's 7.1 ms (about 141 Hz) on the 0.5 ms tick: 142.9 Hz, +1.4 %
feedback_period_s: 0.001  # the reflected force at the haptic rate
controller:
  mode: stream            # real-time external control: a joint sample every cycle
duration_s: 150
initial_q_deg: [-15.9454, 2.6001, 141.1503, 0, 36.2496, -15.9454]   # the gripper open, pointing down, 60 mm above tube A's lip
operator:
  model: haptic_operator
  subject: 2              # the experiment sets it per subject (0 and 1 are the experienced ones)
plugins:
  - type: haptic_linkage
    name: haptic
    spring: true
    tools: false
  - type: pour_monitor
    name: pour
checks:
  pour.volume_b_ml: {min: 10}   # section 4: success is at least 10 of the 11 mL in tube B
log:
  trajectory_rate_hz: 50
