description: test arm follows three waypoints
default: true
robot: testarm
seed: 7
duration_s: 10
plugins:
  - type: joint_waypoints
    waypoints_deg:
      - [45, -30]
      - [-60, 90]
      - [0, 0]
    tolerance_deg: 0.5
    dwell_s: 0.1
checks:
  joint_waypoints.waypoints_reached: {min: 3}
  robot.max_speed_ratio: {max: 1.05}
