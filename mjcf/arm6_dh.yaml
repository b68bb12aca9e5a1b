# The 6-DOF spatial arm of mjcf/arm6.xml as a standard DH table
# (A_i = Trans_z(d) Rot_z(theta) Trans_x(a) Rot_x(alpha); m, rad). For a revolute joint theta
# is the offset added to q_i. An anthropomorphic arm with a spherical wrist: shoulder 0.30 m
# above the base, upper arm 0.40 m, forearm 0.35 m, tool flange 0.10 m beyond the wrist.
# mjcf/arm6.xml is `vmsim mjcf mjcf/arm6_dh.yaml --name arm6`; a test checks that
# mj_jacSite on it equals the DH Jacobian of this table.
joints:
  - {name: shoulder_pan,  type: revolute, d: 0.30, a: 0.00, alpha:  1.5707963267948966, theta: 0}
  - {name: shoulder_lift, type: revolute, d: 0.00, a: 0.40, alpha:  0.0,                theta: 1.5707963267948966}
  - {name: elbow,         type: revolute, d: 0.00, a: 0.00, alpha:  1.5707963267948966, theta: 1.5707963267948966}
  - {name: wrist_roll,    type: revolute, d: 0.35, a: 0.00, alpha: -1.5707963267948966, theta: 0}
  - {name: wrist_pitch,   type: revolute, d: 0.00, a: 0.00, alpha:  1.5707963267948966, theta: 0}
  - {name: wrist_yaw,     type: revolute, d: 0.10, a: 0.00, alpha:  0.0,                theta: 0}
