# Floating base, dynamic mode: an underwater vehicle-manipulator system (mjcf/uvms.xml:
# a 240 kg neutrally buoyant hull on a free joint with a 6-D thruster wrench and a 5-DOF arm)
# tracks a target on a tilted circle of radius 1.2 m whose far side is 2.4 m ahead of the
# arm's start: beyond the arm's reach (~1 m), so the vehicle must swim.
# zeta = [u v w p q r | 5 arm joint rates]: the vehicle's body-frame twist first.
# Dynamic mode: mj_step physics with gravity, buoyancy and fluid drag; the commanded twist is
# tracked by the vehicle's velocity loop through the thrusters (vehicle.kv, vehicle.ki), the
# arm by the joint velocity loop, and the arm's motion pushes the hull.
model:
  mjcf: ../mjcf/uvms.xml
  site: ee
  q0: [0, 0.6, -1.2, 0.6, 0]        # rad; the end-effector 1.24 m ahead of the hull centre
vehicle:
  type: floating
  body: vehicle
  lock: false                       # true: arm only (the target is then out of reach)
sim:
  mode: dynamic
  duration: 20          # s: one loop
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: position
target:
  path: circle
  point: [2.439, 0, -0.308]         # centre, m: the start (phase pi) is the end-effector
  radius: 1.2                       # m
  normal: [0, 0.3, 1]               # tilted plane: the target also rises and sinks 0.34 m
  period: 20                        # s per loop (0.38 m/s)
  phase: 3.141592653589793          # rad
controller:
  method: wdls
  damping: 0.02
  gain: 2               # 1/s
  feedforward: true
  # per-DOF weights over zeta: roll/pitch of the hull expensive (keep it level), yaw and
  # translation moderate, the arm cheap
  weights: [2, 2, 2, 50, 50, 5, 1, 1, 1, 1, 1]
  # m/s for u v w, rad/s for p q r and the arm joints
  speed_limit: [0.6, 0.6, 0.6, 0.3, 0.3, 0.4, 1.5, 1.5, 1.5, 1.5, 1.5]
low_level:
  kv: 40
  ki: 200
  gravity_compensation: false
