# The seeds' 2-link planar arm (lecture 2, 4.2) reaching a static target inside the workspace (r = 1.28 m < a1 + a2 = 1.75 m),
# solved with the dls method.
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
  point: [0.8, 1.0, 0]    # m
controller:
  method: dls
  damping: 0.1          # m
  gain: 2                # 1/s
  speed_limit: 4         # rad/s
