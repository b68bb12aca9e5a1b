# A Panda-class 7-DOF arm (mjcf/panda.xml: Franka's modified-DH kinematics and joint ranges,
# Menagerie-style MJCF with position servos, a gripper and a "home" keyframe) tracks a circle
# with its tool centre point, position and orientation (pose task). The run starts from the
# model's "home" keyframe (neither model.q0 nor model.keyframe is given; summary.json says so)
# and controls the seven arm joints on the chain to site "tcp", not the gripper's fingers.
model:
  mjcf: ../mjcf/panda.xml
  site: tcp
sim:
  mode: kinematic
  duration: 4
  timestep: 0.002
  control_every: 5
task:
  space: pose
target:
  path: circle
  point: [0.4545, 0.0, 0.5211]    # centre, m: phase 0 starts at the tcp's home position
  radius: 0.1
  period: 4
  rpy: [3.141592653589793, 0, 0]  # the tcp's home orientation: z down
controller:
  method: dls
  damping: 0.02
  gain: 4
  speed_limit: 2.0
