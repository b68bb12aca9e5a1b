# Task-priority control of the wheeled mobile manipulator (docs/task_priority.md), kinematic
# mode: the end-effector follows the figure-8 of configs/wheeled_kinematic.yaml; below it the
# base keeps its heading toward +x where it can (vehicle_heading) and the arm keeps its start
# posture with the redundancy left. zeta = [v omega | 4 arm joint rates]: 6 DOF for 3 + 1 + 4
# task rows.
model:
  mjcf: ../mjcf/wheeled_arm.xml
  site: ee
  q0: [0, 0.5, 1.2, 0.6]            # rad
vehicle:
  type: wheeled
  body: chassis
  wheel_joints: [wheel_left, wheel_right]
sim:
  mode: kinematic
  duration: 20          # s
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: position
target:
  path: figure8
  point: [0.6548, 0, 0.4786]        # m
  amplitude: [1.8, 1.2]             # m
  normal: [0, 0, 1]
  period: 20                        # s
tasks:
  - {type: ee}
  - {type: vehicle_heading, yaw: 0, gain: 0.5}
  - {type: posture, gain: 0.5}
controller:
  method: dls
  damping: 0.02
  gain: 2               # 1/s
  priority: recursive
  speed_limit: [1.0, 1.5, 1.5, 1.5, 1.5, 1.5]
