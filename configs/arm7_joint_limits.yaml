# The 7-DOF arm with the iiwa-class ranges (mjcf/arm7.xml from mjcf/arm7_dh.yaml) on a target
# that needs its redundancy to stay in range (docs/task_priority.md): from this start the
# minimum-norm motion drives joints into their range ends. The ranges make the default stack
# [joint_limits, ee] (tasks absent) and switch the hard range guarantee on: the set-based task
# holds each joint at the edge of its margin and the ee task settles with the redundancy
# left, where the guarantee alone (`--set "tasks=[{type: ee}]"`) stops the joint at its range
# end and loses the target by about 5 mm.
model:
  mjcf: ../mjcf/arm7.xml
  site: ee
  q0: [-1.6130, 0.6856, 0.8459, 0.1498, -1.3264, 1.5937, 1.4554]   # rad
sim:
  mode: kinematic
  duration: 8           # s
task:
  space: position
target:
  path: static
  point: [-0.740, 0.007, 0.841]     # m
controller:
  method: dls
  gain: 2               # 1/s
  joint_limits: true    # the default: ranges are never left
