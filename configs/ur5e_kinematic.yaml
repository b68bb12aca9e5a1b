# A UR5e-class 6-DOF arm (mjcf/ur5e.xml: Universal Robots' DH table, Menagerie-style MJCF
# with position servos and a "home" keyframe) tracks a circle with its flange, position and
# orientation, starting from "home".
model:
  mjcf: ../mjcf/ur5e.xml
  site: flange
sim:
  mode: kinematic
  duration: 4
  timestep: 0.002
  control_every: 5
task:
  space: pose
target:
  path: circle
  point: [-0.2333, 0.4919, 0.4879]  # centre, m: phase 0 starts at the flange's home position
  radius: 0.1
  period: 4
  rpy: [3.141592653589793, 0, 0]    # the flange's home orientation: z down
controller:
  method: dls
  damping: 0.02
  gain: 4
  speed_limit: 2.0
