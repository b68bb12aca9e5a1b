# The seeds' tracking comparison (lecture 2, 4.3): the 2-link planar arm tracks a target
# moving on a circle with feedforward and K = 10. The error decays as exp(-K t) from the
# initial offset; with K = 10 it is gone in ~0.5 s, with K = 1 it takes ~5 s.
model:
  mjcf: ../mjcf/planar2.xml
  q0: [0.2, 1.4]         # rad
sim:
  mode: kinematic
  duration: 10           # s
task:
  space: planar
target:
  path: circle
  point: [0.9, 0.6, 0]   # centre, m
  radius: 0.3            # m
  period: 5              # s per loop
controller:
  method: pinv
  gain: 10               # 1/s
  feedforward: true
