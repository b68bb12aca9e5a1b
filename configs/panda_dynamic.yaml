# panda_kinematic.yaml in dynamic mode: mj_step physics with gravity, and the Panda's own
# position servos drive its joints (low_level.drive: auto finds one <general> position
# servo per arm joint): each servo's ctrl is a reference integrated from the resolved-rate
# command. vmsim's torque loop does not run, so nothing fights the servos; the gripper's
# tendon actuator stays at the keyframe's ctrl (a warning says so). summary.json: "drive".
model:
  mjcf: ../mjcf/panda.xml
  site: tcp
  keyframe: home
sim:
  mode: dynamic
  duration: 4
  timestep: 0.002
  control_every: 5
low_level:
  drive: auto
task:
  space: pose
target:
  path: circle
  point: [0.4545, 0.0, 0.5211]
  radius: 0.1
  period: 4
  rpy: [3.141592653589793, 0, 0]
controller:
  method: dls
  damping: 0.02
  gain: 4
  speed_limit: 2.0
