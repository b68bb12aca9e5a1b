# The default experiment in dynamic mode: full mj_step physics with gravity; a low-level
# joint velocity loop (tau = qfrc_bias + M(q) (kv e_v + ki int e_v)) follows the
# resolved-rate command at every 2 ms physics step.
model:
  mjcf: ../mjcf/arm6.xml
  q0: [0, -0.3, -2.0, 0, -0.8, 0]
sim:
  mode: dynamic
  duration: 10
  timestep: 0.002
  control_every: 5
low_level:
  kv: 80                 # 1/s
  ki: 400                # 1/s^2
  gravity_compensation: true
task:
  space: pose
target:
  path: circle
  point: [0.40, 0.0, 0.35]
  radius: 0.12
  period: 5
  rpy: [3.141592653589793, 0, 0]
controller:
  method: dls
  damping: 0.02
  gain: 4
  speed_limit: 3.0
