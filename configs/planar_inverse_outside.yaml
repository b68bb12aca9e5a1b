# The seeds' 2-link planar arm (lecture 2, 4.2) reaching a static target outside the workspace (r = 2.24 m > a1 + a2 = 1.75 m): the arm stretches towards it, into the boundary singularity theta2 = 0,
# solved with the inverse method.
model:
  mjcf: ../mjcf/planar2.xml
  q0: [0.3, 1.2]         # rad
sim:
  mode: kinematic
  duration: 6            # s
task:
  space: planar          # x, y of the end-effector
target:
  path: static
  point: [2.0, 1.0, 0]    # m
controller:
  method: inverse
  gain: 2                # 1/s
  speed_limit: 4         # rad/s
