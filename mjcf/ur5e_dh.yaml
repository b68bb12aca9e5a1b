# A UR5e-class 6-DOF arm: Universal Robots' published standard DH parameters of the UR5e
# (A_i = Trans_z(d) Rot_z(theta) Trans_x(a) Rot_x(alpha); m, rad). Frame 6 is the tool
# flange. mjcf/ur5e.xml is the same arm written by hand in MuJoCo Menagerie's style; a test
# checks that its mj_jacSite at site "flange" equals this table's Jacobian.
# Joint ranges: +-2 pi, the elbow +-pi.
convention: standard
joints:
  - {name: shoulder_pan,  type: revolute, d: 0.1625, a:  0.0,    alpha:  1.5707963267948966, theta: 0}
  - {name: shoulder_lift, type: revolute, d: 0.0,    a: -0.425,  alpha:  0.0,                theta: 0}
  - {name: elbow,         type: revolute, d: 0.0,    a: -0.3922, alpha:  0.0,                theta: 0}
  - {name: wrist_1,       type: revolute, d: 0.1333, a:  0.0,    alpha:  1.5707963267948966, theta: 0}
  - {name: wrist_2,       type: revolute, d: 0.0997, a:  0.0,    alpha: -1.5707963267948966, theta: 0}
  - {name: wrist_3,       type: revolute, d: 0.0996, a:  0.0,    alpha:  0.0,                theta: 0}
