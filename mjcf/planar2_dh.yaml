# The seeds' planar 2-link arm (lecture 2, 4.1): two revolute joints about the world z axis,
# link lengths a1 = 1.0 m and a2 = 0.75 m, so det J = a1 a2 sin(theta2) and the reachable
# workspace is the annulus 0.25 m <= r <= 1.75 m around the base.
# mjcf/planar2.xml is `vmsim mjcf mjcf/planar2_dh.yaml --name planar2`.
joints:
  - {name: theta1, type: revolute, d: 0, a: 1.00, alpha: 0, theta: 0}
  - {name: theta2, type: revolute, d: 0, a: 0.75, alpha: 0, theta: 0}
