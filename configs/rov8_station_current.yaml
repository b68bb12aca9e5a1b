# Station keeping in a current: the ROV of mjcf/rov8_arm4.xml holds its end effector on a
# static target while a 0.2 m/s current (world frame, MuJoCo's medium velocity
# mjOption.wind) pushes it; the vehicle loop's integral term takes out the constant drag.
# The thrust is a first-order lag of 0.05 s behind the allocated command.
model:
  mjcf: ../mjcf/rov8_arm4.xml
  site: ee
  q0: [0, 0.5, -1.0, 0]             # rad
vehicle:
  type: floating
  body: rov
  buoyancy:
    volume: 0.011                   # m^3: neutral
    center: [0, 0, 0.02]            # m, vehicle frame
  thruster_time_constant: 0.05      # s
environment:
  current: [0.2, 0.1, 0]            # m/s, world frame
sim:
  mode: dynamic
  duration: 15          # s
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: position
target:
  path: static
  point: [0.5159, 0, -0.1112]       # m: the end effector's start
controller:
  method: wdls
  damping: 0.02
  gain: 2               # 1/s
  weights: [2, 2, 2, 50, 50, 5, 1, 1, 1, 1]
  speed_limit: [0.5, 0.5, 0.5, 0.3, 0.3, 0.4, 1.5, 1.5, 1.5, 1.5]
low_level:
  kv: 40
  ki: 200
  gravity_compensation: false
