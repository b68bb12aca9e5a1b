# A Panda-class 7-DOF arm: Franka Emika's published kinematics, a modified (Craig) DH table
# (A_i = Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i); row i holds a_{i-1},
# alpha_{i-1} as a, alpha; m, rad). The flange is a further Trans_z(0.107) beyond frame 7:
# at q = 0 it is at (0.088, 0, 0.926) m. mjcf/panda.xml is the same arm written by hand in
# MuJoCo Menagerie's style; a test checks that its mj_jacSite at site "flange" equals this
# table's Jacobian (with the flange as the tool). Joint ranges [rad], Franka's datasheet:
#   q1 +-2.8973, q2 +-1.7628, q3 +-2.8973, q4 [-3.0718, -0.0698], q5 +-2.8973,
#   q6 [-0.0175, 3.7525], q7 +-2.8973
convention: modified
joints:
  - {name: joint1, type: revolute, a:  0.0,    d: 0.333, alpha:  0.0,                 theta: 0}
  - {name: joint2, type: revolute, a:  0.0,    d: 0.0,   alpha: -1.5707963267948966, theta: 0}
  - {name: joint3, type: revolute, a:  0.0,    d: 0.316, alpha:  1.5707963267948966, theta: 0}
  - {name: joint4, type: revolute, a:  0.0825, d: 0.0,   alpha:  1.5707963267948966, theta: 0}
  - {name: joint5, type: revolute, a: -0.0825, d: 0.384, alpha: -1.5707963267948966, theta: 0}
  - {name: joint6, type: revolute, a:  0.0,    d: 0.0,   alpha:  1.5707963267948966, theta: 0}
  - {name: joint7, type: revolute, a:  0.088,  d: 0.0,   alpha:  1.5707963267948966, theta: 0}
