# The seeds' comparison (lecture 2, 4.3 "Tracking a moving object"): the planar 2-link arm
# follows a target on a circle under zeta = J^-1 (sigma_d_dot + K e), with K = 1 and K = 10,
# with and without the feedforward term sigma_d_dot.
#   vmsim sweep configs/sweeps/tracking_gain.yaml        -> out/sweeps/tracking_gain/
# Expected: with feedforward the error decays as e^(-K t) to ~0; without it a lag remains
# (on this circle ~ r w / sqrt(K^2 + w^2): 0.23 m at K = 1, 0.037 m at K = 10).
base: ../planar2_tracking.yaml
name: tracking_gain
grid:
  controller.feedforward: [true, false]
  controller.gain: [1, 10]          # 1/s
rank_by: rms_position_error_m
