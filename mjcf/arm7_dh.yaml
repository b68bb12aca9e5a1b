# A 7-DOF S-R-S arm of the KUKA LBR iiwa 7 class as a standard DH table
# (A_i = Trans_z(d) Rot_z(theta) Trans_x(a) Rot_x(alpha); m, rad), with the published joint
# ranges of that class: +-170, +-120, +-170, +-120, +-170, +-120, +-175 deg.
# Shoulder 0.34 m above the base, upper arm 0.40 m, forearm 0.40 m, flange 0.126 m beyond the
# wrist; at q = 0 the arm stands straight up (ee at z = 1.266 m). Axes at q = 0:
# z, y, z, -y, z, y, z (shoulder, elbow and wrist spherical: one spare DOF for a full pose).
# mjcf/arm7.xml is `vmsim mjcf mjcf/arm7_dh.yaml --name arm7`; tests check the table against
# an independent product-of-exponentials computation and mj_jacSite against its DH Jacobian.
joints:
  - {name: a1, type: revolute, d: 0.340, a: 0, alpha: -1.5707963267948966, theta: 0, range: [-2.9670597283903604, 2.9670597283903604]}
  - {name: a2, type: revolute, d: 0.000, a: 0, alpha:  1.5707963267948966, theta: 0, range: [-2.0943951023931953, 2.0943951023931953]}
  - {name: a3, type: revolute, d: 0.400, a: 0, alpha:  1.5707963267948966, theta: 0, range: [-2.9670597283903604, 2.9670597283903604]}
  - {name: a4, type: revolute, d: 0.000, a: 0, alpha: -1.5707963267948966, theta: 0, range: [-2.0943951023931953, 2.0943951023931953]}
  - {name: a5, type: revolute, d: 0.400, a: 0, alpha: -1.5707963267948966, theta: 0, range: [-2.9670597283903604, 2.9670597283903604]}
  - {name: a6, type: revolute, d: 0.000, a: 0, alpha:  1.5707963267948966, theta: 0, range: [-2.0943951023931953, 2.0943951023931953]}
  - {name: a7, type: revolute, d: 0.126, a: 0, alpha:  0.0,                theta: 0, range: [-3.0543261909900767, 3.0543261909900767]}
