# Task-priority control of the UVMS (docs/task_priority.md), kinematic mode: the hull starts
# rolled and pitched by 0.2 rad; a stack of three tasks in priority order
#   1. ee: the end-effector tracks the tilted circle of configs/uvms_kinematic.yaml,
#   2. vehicle_attitude: the hull levels (roll, pitch -> 0) in the ee task's null space, as
#      (1 - K dt)^k while the arm tracks,
#   3. posture: the arm stays near its start configuration with what redundancy is left.
# zeta = [u v w p q r | 5 arm joint rates]: 11 DOF for 3 + 2 + 5 task rows; the posture is
# the conflicting level (it gets the least-squares optimum of its projected problem).
model:
  mjcf: ../mjcf/uvms.xml
  site: ee
  q0: [0, 0.6, -1.2, 0.6, 0]        # rad
vehicle:
  type: floating
  body: vehicle
  eta0: [0, 0, 0, 0.2, 0.2, 0]      # m, rad: rolled and pitched by 0.2 rad
sim:
  mode: kinematic
  duration: 20          # s: one loop
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: position
target:
  path: circle
  point: [2.439, 0, -0.308]         # m
  radius: 1.2                       # m
  normal: [0, 0.3, 1]
  period: 20                        # s
  phase: 3.141592653589793          # rad
tasks:                              # priority order, highest first
  - {type: ee}
  - {type: vehicle_attitude, axes: [roll, pitch], rpy: [0, 0, 0], gain: 1}
  - {type: posture, gain: 0.5}      # toward model.q0
controller:
  method: dls           # each level solved with dls on J_i N_{i-1}
  damping: 0.02
  gain: 2               # 1/s, the ee task
  priority: recursive
  speed_limit: [0.6, 0.6, 0.6, 0.3, 0.3, 0.4, 1.5, 1.5, 1.5, 1.5, 1.5]
