# How the wdls weights split the work between the hull and the arm of the UVMS (dynamic mode,
# mjcf/uvms.xml in water): the target circle of configs/uvms_dynamic.yaml reaches beyond the
# arm, so the hull must swim; dearer hull DOFs leave more to the arm. Crossed with the gain K.
#   vmsim sweep configs/sweeps/uvms_weights.yaml         -> out/sweeps/uvms_weights/
# zeta = [u v w p q r | 5 arm joint rates]; weights large = expensive (moves less).
base: ../uvms_dynamic.yaml
name: uvms_weights
runs:
  - label: hull cheap
    set: {controller.weights: [1, 1, 1, 10, 10, 1, 1, 1, 1, 1, 1]}
  - label: shipped
    set: {controller.weights: [2, 2, 2, 50, 50, 5, 1, 1, 1, 1, 1]}
  - label: hull dear
    set: {controller.weights: [20, 20, 20, 500, 500, 50, 1, 1, 1, 1, 1]}
grid:
  controller.gain: [1, 2, 5]        # 1/s
rank_by: rms_position_error_m
