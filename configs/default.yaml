# The default experiment: the 6-DOF arm (mjcf/arm6.xml) tracks a target moving on a
# horizontal circle, with the tool pointing down (6-D pose task), under resolved-rate
# control with feedforward: zeta = J# (sigma_d_dot + K e).
model:
  mjcf: ../mjcf/arm6.xml
  site: ee
  q0: [0, -0.3, -2.0, 0, -0.8, 0]   # rad; the tool points down, 0.12 m from the circle
sim:
  mode: kinematic
  duration: 10          # s: two loops
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: pose
target:
  path: circle
  point: [0.40, 0.0, 0.35]   # centre, m
  radius: 0.12               # m
  normal: [0, 0, 1]
  period: 5                  # s per loop
  orientation: fixed
  rpy: [3.141592653589793, 0, 0]   # tool z axis down
controller:
  method: dls
  damping: 0.02
  gain: 4               # 1/s
  feedforward: true
  speed_limit: 3.0      # rad/s per joint
