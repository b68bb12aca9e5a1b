# Task-priority control of the over-actuated ROV (mjcf/rov8_arm4.xml), dynamic mode: the circle
# of configs/rov8_circle.yaml with a stack in priority order (docs/task_priority.md)
#   1. joint_limits: the arm's ranges (smooth activation),
#   2. ee: the end effector tracks the circle,
#   3. vehicle_attitude: the hull levels (roll, pitch -> 0) with the redundancy left,
# each level solved with dls on the projection of the levels above; the thrusters allocate
# the velocity loop's body wrench (docs/vehicles.md). Measured: ee rms 1.5 mm; the hull within
# 0.8 mrad of level in roll, 0.1 mrad in pitch (0.030 and 0.062 rad without the attitude task).
model:
  mjcf: ../mjcf/rov8_arm4.xml
  site: ee
  q0: [0, 0.5, -1.0, 0]             # rad
vehicle:
  type: floating
  body: rov
  buoyancy:
    volume: 0.011                   # m^3: neutral (11 kg hull)
    center: [0, 0, 0.02]            # m, vehicle frame
sim:
  mode: dynamic
  duration: 20          # s: one loop
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: position
target:
  path: circle
  point: [0.9159, 0, -0.1112]       # centre, m
  radius: 0.4                       # m
  normal: [0, 0, 1]
  period: 20                        # s
  phase: 3.141592653589793          # rad
tasks:                              # priority order, highest first
  - {type: joint_limits}
  - {type: ee}
  - {type: vehicle_attitude, axes: [roll, pitch], rpy: [0, 0, 0], gain: 1}
controller:
  method: dls
  damping: 0.02
  gain: 2               # 1/s
  speed_limit: [0.5, 0.5, 0.5, 0.3, 0.3, 0.4, 1.5, 1.5, 1.5, 1.5]
low_level:
  kv: 40
  ki: 200
  gravity_compensation: false
