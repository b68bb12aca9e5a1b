# The seeds' open-loop scheme q(k+1) = q(k) + J^-1 x_dot dt (lecture 2, 2.2): no feedback, so
# the end-effector drifts away from the moving target (compare tracking_k1.yaml).
model:
  mjcf: ../mjcf/planar2.xml
  q0: [-0.12107176128838698, 1.4117938622093784]   # rad: the end-effector starts on the target
sim:
  mode: kinematic
  duration: 10           # s
  control_every: 25      # a coarse 20 Hz control period makes the drift visible
task:
  space: planar
target:
  path: circle
  point: [0.9, 0.6, 0]
  radius: 0.3
  period: 5
  phase: 0
controller:
  method: inverse
  open_loop: true
