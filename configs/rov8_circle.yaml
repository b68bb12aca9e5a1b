# Over-actuated ROV (mjcf/rov8_arm4.xml: BlueROV2 Heavy class, 11 kg, 8 thrusters, a 4-DOF
# light arm), dynamic mode: the end effector tracks a horizontal circle of radius 0.4 m whose
# far side is 0.8 m ahead of the arm's start, beyond its reach (~0.36 m), so the ROV swims.
# The velocity loop's body wrench is allocated to the eight thrusters within -40 .. 50 N each
# (docs/vehicles.md, "Allocation"); the center of buoyancy 2 cm above the COM gives a
# righting moment.
model:
  mjcf: ../mjcf/rov8_arm4.xml
  site: ee
  q0: [0, 0.5, -1.0, 0]             # rad; the end effector 0.52 m ahead of the COM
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
  point: [0.9159, 0, -0.1112]       # centre, m: the start (phase pi) is the end effector
  radius: 0.4                       # m
  normal: [0, 0, 1]
  period: 20                        # s per loop (0.13 m/s)
  phase: 3.141592653589793          # rad
controller:
  method: wdls
  damping: 0.02
  gain: 2               # 1/s
  # zeta = [u v w p q r | arm_yaw arm_shoulder arm_elbow arm_wrist_roll]: roll and pitch of
  # the hull expensive (keep it level), the arm cheap
  weights: [2, 2, 2, 50, 50, 5, 1, 1, 1, 1]
  speed_limit: [0.5, 0.5, 0.5, 0.3, 0.3, 0.4, 1.5, 1.5, 1.5, 1.5]
low_level:
  kv: 40
  ki: 200
  gravity_compensation: false
