# The 7-DOF arm reaching around a pillar (mjcf/arm7_obstacle.xml: arm7.xml and a capsule of
# radius 0.06 m), docs/task_priority.md: the target sits behind the pillar, so the straight
# path of the end effector runs through it. The obstacle task (set-based, above the ee task)
# keeps every link at least 0.05 m from the pillar: its activation rises smoothly from 0 at
# 0.15 m (min_distance + margin) to 1 at 0.05 m, and the clearance guarantee scales any command
# that would come closer. The arm bends around the pillar and the ee settles behind it; with
# the ee task alone (`--set "tasks=[{type: ee}]"`) the arm runs through the pillar.
model:
  mjcf: ../mjcf/arm7_obstacle.xml
  site: ee
  q0: [0, 0.5, 0, -1.2, 0, 0.8, 0]   # rad
sim:
  mode: kinematic
  duration: 8           # s
task:
  space: position
target:
  path: static
  point: [0.5, -0.5, 0.5]            # m
tasks:                               # priority order, highest first
  - {type: joint_limits}
  - {type: obstacle, geoms: [pillar], min_distance: 0.05, margin: 0.1, gain: 2}
  - {type: ee}
controller:
  method: dls
  damping: 0.1          # the ee level meets the pillar's row near-parallel: damping bounds it
  gain: 1               # 1/s
