# The seeds' tracking experiment (lecture 2, 4.3): the planar 2-link arm (a1 = 1.0 m,
# a2 = 0.75 m, mjcf/planar2.xml) follows a target moving on a circle in its plane under
# zeta = J^-1 (sigma_d_dot + K e); the end-effector starts 0.22 m from the target.
# configs/sweeps/tracking_gain.yaml compares K = 1 and K = 10 with and without feedforward.
model:
  mjcf: ../mjcf/planar2.xml
  site: ee
  q0: [-0.24, 1.64]      # rad: end-effector at (1.1, 0.5) m
sim:
  mode: kinematic
  duration: 10           # s: two loops
  timestep: 0.002        # s
  control_every: 5       # control at 100 Hz
task:
  space: planar          # (x, y)
target:
  path: circle
  point: [1.0, 0.4, 0]   # centre, m; radius 0.3 m keeps it inside the workspace annulus
  radius: 0.3            # m
  normal: [0, 0, 1]
  period: 5              # s per loop: 0.38 m/s
controller:
  method: inverse        # the seeds' J^-1 (the Jacobian is 2 x 2)
  gain: 1                # 1/s
  feedforward: true
