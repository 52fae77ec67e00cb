# Smoke test of the UR5 twin: joint waypoints followed at 180 deg/s per joint.
description: UR5 follows four joint waypoints under its speed and acceleration limits
default: true
robot: ur5
seed: 1
duration_s: 20
plugins:
  - type: joint_waypoints
    waypoints_deg:
      - [45, -120, 100, -70, -90, 30]
      - [-90, -45, -60, -120, 60, -180]
      - [180, -90, 45, 0, -45, 270]
      - [0, -90, 90, -90, -90, 0]
    tolerance_deg: 0.5
    dwell_s: 0.2
checks:
  joint_waypoints.waypoints_reached: {min: 4}
  joint_waypoints.max_final_error_deg: {max: 0.5}
  robot.max_speed_ratio: {max: 1.05}
  robot.commands_refused: {max: 0}
