# Task stacks and their order on the UVMS (docs/task_priority.md): the hull starts rolled and
# pitched by 0.2 rad (configs/uvms_task_priority.yaml); compared are the ee task alone, ee with
# hull levelling, the shipped three-level stack, and levelling above the ee task; crossed with
# the two priority schemes.
#   vmsim sweep configs/sweeps/priority.yaml         -> out/sweeps/priority/
base: ../uvms_task_priority.yaml
name: priority
runs:
  - label: ee only
    set: {tasks: [{type: ee}]}
  - label: ee > attitude
    set: {tasks: [{type: ee}, {type: vehicle_attitude, axes: [roll, pitch], gain: 1}]}
  - label: ee > attitude > posture
    set: {tasks: [{type: ee}, {type: vehicle_attitude, axes: [roll, pitch], gain: 1}, {type: posture, gain: 0.5}]}
  - label: attitude > ee > posture
    set: {tasks: [{type: vehicle_attitude, axes: [roll, pitch], gain: 1}, {type: ee}, {type: posture, gain: 0.5}]}
grid:
  controller.priority: [recursive, singularity_robust]
rank_by: rms_position_error_m
