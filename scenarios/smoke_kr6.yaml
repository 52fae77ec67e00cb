# Smoke test of the KR 6 R900 sixx twin: joint waypoints under KUKA's axis speeds.
description: KR6 follows four joint waypoints under its speed and acceleration limits
default: true
robot: kr6
seed: 1
duration_s: 20
plugins:
  - type: joint_waypoints
    waypoints_deg:
      - [90, -60, 60, 90, 45, 180]
      - [-120, -120, 120, -150, -90, -300]
      - [30, -30, 20, 0, 100, 0]
      - [0, -90, 90, 0, 0, 0]
    tolerance_deg: 0.5
    dwell_s: 0.2
checks:
  joint_waypoints.waypoints_reached: {min: 4}
  joint_waypoints.max_final_error_deg: {max: 0.5}
  robot.max_speed_ratio: {max: 1.05}
  robot.commands_refused: {max: 0}
