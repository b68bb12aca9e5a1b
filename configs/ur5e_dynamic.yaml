# ur5e_kinematic.yaml in dynamic mode, driven by the UR5e's own position servos
# (low_level.drive: actuators; it would be an error if a joint had none).
model:
  mjcf: ../mjcf/ur5e.xml
  site: flange
sim:
  mode: dynamic
  duration: 4
  timestep: 0.002
  control_every: 5
low_level:
  drive: actuators
task:
  space: pose
target:
  path: circle
  point: [-0.2333, 0.4919, 0.4879]
  radius: 0.1
  period: 4
  rpy: [3.141592653589793, 0, 0]
controller:
  method: dls
  damping: 0.02
  gain: 4
  speed_limit: 2.0
