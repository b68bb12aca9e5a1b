# The Panda-class arm under the UVMS hull (mjcf/uvms_panda.xml), floating base, kinematic
# mode: zeta = [u v w p q r | 7 arm joint rates]. The target moves away from the arm's home
# position at 0.3 m/s, so the hull has to follow. The "home" keyframe sets the hull pose and
# the arm posture; the controlled joints are the chain from the hull to the tcp (the
# gripper's fingers are not in zeta).
model:
  mjcf: ../mjcf/uvms_panda.xml
  site: tcp
vehicle:
  type: floating
  body: vehicle
sim:
  mode: kinematic
  duration: 4
  timestep: 0.002
  control_every: 5
task:
  space: position
target:
  path: line
  point: [0.8045, 0.0, -0.7211]   # m: the tcp at home
  velocity: [0.3, 0.05, 0.05]     # m/s
controller:
  method: wdls
  damping: 0.02
  gain: 2
  # roll/pitch of the hull expensive (keep it level), the arm cheap
  weights: [2, 2, 2, 50, 50, 5, 1, 1, 1, 1, 1, 1, 1]
  speed_limit: 1.0
