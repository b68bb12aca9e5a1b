# Wheeled base, dynamic mode: a differential-drive mobile manipulator (mjcf/wheeled_arm.xml:
# chassis on a free joint, two driven wheels r = 0.1 m, track 0.48 m, casters, 4-DOF arm)
# follows a target on a horizontal figure-8 3.6 m long and 1.2 m wide: it has to drive,
# and turn left and right, far beyond the arm's reach (~0.8 m).
# zeta = [v omega | 4 arm joint rates]: forward speed and yaw rate of the axle midpoint first.
# Dynamic mode: mj_step physics; nu is commanded as wheel speeds (v -/+ omega b/2) / r to the
# wheels' velocity servos, so the base really drives through contact and friction (it may
# slip a little sideways: summary.json vehicle.peak_lateral_slip_mps).
model:
  mjcf: ../mjcf/wheeled_arm.xml
  site: ee
  q0: [0, 0.5, 1.2, 0.6]            # rad; the end-effector 0.65 m ahead of the axle, 0.48 m up
vehicle:
  type: wheeled
  body: chassis
  wheel_joints: [wheel_left, wheel_right]
  lock: false                       # true: arm only (the target is then out of reach)
sim:
  mode: dynamic
  duration: 20          # s: one figure-8
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: position
target:
  path: figure8
  point: [0.6548, 0, 0.4786]        # centre, m: the end-effector's start
  amplitude: [1.8, 1.2]             # m, along x and y
  normal: [0, 0, 1]
  period: 20                        # s
controller:
  method: wdls
  damping: 0.02
  gain: 2               # 1/s
  feedforward: true
  weights: [1, 0.5, 5, 5, 5, 5]     # v, omega cheap; the arm 5x dearer, so the base drives and turns
  speed_limit: [1.0, 1.5, 1.5, 1.5, 1.5, 1.5]   # m/s for v, rad/s for omega and the joints
