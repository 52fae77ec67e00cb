# Seed 002 (human-scale VR catching, KUKA KR6): the defaults of the `ball_catching` plugin. A
# scenario's ball_catching entry takes the same keys. Where the text gives a number it is cited;
# the rest the text leaves to "the designer" / "the developer" and is chosen here (docs/SEED002.md).

# ball modes: physical (MuJoCo's free body) or seed (the animation engine of section 3.2)
mode: physical
# the main loop: hand positions are recorded, the machines run and the engine steps once per
# cycle (section 3.3 "at each loop cycle of the main program loop"; the rate is not in the text:
# 62.5 Hz, a VR frame rate, 4 KR6 cycles of 4 ms)
loop_period_s: 0.016
# S, the size of the hand-position array (section 3.3, Fig. 7: "an example with an array of size S = 4")
history_size: 4
engine:
  max_force_n: 10.0        # max_force "defined by the developer" (chosen: 17 x the ball's weight)
  max_velocity_m_s: 20.0   # max_velocity (chosen: above a hand throw's 5-12 m/s)
detection:
  hand_radius_m: 0.06      # the hands' detection spheres, "defined by the designer" (chosen: a palm)
  gripper_radius_m: 0.05   # the gripper's (chosen: the 100 mm opening of the KR6 gripper)
glove:
  close_threshold: 0.6     # mean flexion of the 5 sensors at which the hand closes (chosen)
  open_threshold: 0.4      # ... and opens (hysteresis, chosen)
hold_s: 1.0                # state 1 -> 2 "after a certain amount of time" (chosen)
rest:
  height_m: 0.01           # state 6 "on the ground or close to the ground" (chosen)
  speed_m_s: 0.15          # "velocity vector magnitude close to zero" (chosen)
hands:
  gain: 1.0                # "a gain parameter between the user hand movements and the virtual hands"
  offset_seed_m: [0.0, 1.0, 1.8]  # the SPIDAR frame's centre in the room (the user stands at Z = 1.8 m)
planner:
  time_margin_s: 0.06      # arrival at least this long before the ball (latency + servo lag, chosen)
  min_tcp_height_m: 0.25   # no interception lower than this above the floor (links clear the floor)
  speed_scale: 0.9         # the generator uses 90 % of the KR6's speed limits ...
  accel_scale: 0.5         # ... and half its (estimated) acceleration limits: above ~0.5 the
                           # model's A1 torque limit (200 N m) saturates with the arm stretched
                           # sideways, the servo lags and then overshoots the speed limit
  recheck_tolerance_m: 0.02  # a committed point must stay this close to the re-predicted path
  horizon_s: 3.0           # prediction horizon
end_on_rest: true          # a trial ends when the thrown ball is at rest (state 6)
