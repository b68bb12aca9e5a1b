# The seeds' solver comparison (lecture 2, 4.2): inverse, pseudoinverse, Jacobian transpose
# and damped least squares with several damping factors lambda, for a static target inside
# the workspace of the planar 2-link arm (reach 0.25 .. 1.75 m) and one outside it, where the
# arm stretches into the boundary singularity (theta2 -> 0, det J = a1 a2 sin theta2 -> 0).
#   vmsim sweep configs/sweeps/solvers.yaml              -> out/sweeps/solvers/
base: ../planar2_tracking.yaml
name: solvers
set:
  target.path: static
  controller.gain: 2                # 1/s
  sim.duration: 8                   # s
runs:
  - {label: inverse, set: {controller.method: inverse}}
  - {label: pinv, set: {controller.method: pinv}}
  - {label: transpose, set: {controller.method: transpose}}
  - {label: "dls lambda=0.01", set: {controller.method: dls, controller.damping: 0.01}}
  - {label: "dls lambda=0.1", set: {controller.method: dls, controller.damping: 0.1}}
  - {label: "dls lambda=0.5", set: {controller.method: dls, controller.damping: 0.5}}
grid:
  target.point:                     # m: inside (r = 1.2 m), outside (r = 2.3 m)
    - [0.8, 0.9, 0]
    - [2.2, 0.7, 0]
rank_by: rms_position_error_m
