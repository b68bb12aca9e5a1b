# A URDF arm (mjcf/arm3.urdf: three revolute joints and a fixed tool link, no sites): the end
# effector is a body, the tool link tool0 (fixed links stay bodies when vmsim loads a URDF).
model:
  urdf: ../mjcf/arm3.urdf
  body: tool0
  offset: [0, 0, 0]               # m, in tool0's frame
  q0: [0, 0.5, -1.0]              # rad
sim:
  mode: kinematic
  duration: 4
task:
  space: position
target:
  path: circle
  point: [0.4704, 0.0, 0.2740]    # centre, m: phase 0 starts at tool0
  radius: 0.1
  period: 4
controller:
  method: dls
  gain: 4
