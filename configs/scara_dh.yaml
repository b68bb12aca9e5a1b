# An arm given as an inline DH table (revolute, revolute, prismatic: a SCARA); vmsim builds
# the MJCF from it. The target moves on a tilted figure-eight (position task).
model:
  dh:
    - {name: shoulder, type: revolute,  d: 0.5, a: 0.45, alpha: 0,                  theta: 0}
    - {name: elbow,    type: revolute,  d: 0.0, a: 0.35, alpha: 3.141592653589793, theta: 0}
    - {name: quill,    type: prismatic, d: 0.1, a: 0.0,  alpha: 0,                  theta: 0}
  q0: [0.4, 1.2, 0.1]    # rad, rad, m
sim:
  duration: 8
task:
  space: position
target:
  path: figure8
  point: [0.45, 0.2, 0.25]     # m
  amplitude: [0.15, 0.1]       # m
  normal: [0, 0.3, 1]
  period: 4
controller:
  method: dls
  damping: 0.02
  gain: 5
