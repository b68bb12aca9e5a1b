# Under-actuated AUV (mjcf/auv5_arm4.xml: Girona 500 class, 140 kg, 5 thrusters, a 4-DOF
# arm), dynamic mode: B actuates surge, sway, heave, pitch and yaw, not roll, so the
# controller commands those five (vehicle.dofs defaults to them; zeta = [u v w q r | arm]);
# roll is left to the hydrostatics: the center of buoyancy 10 cm above the COM keeps it
# passively bounded while the arm tracks a circle of radius 1 m, 2 m across, beyond its
# reach (~0.7 m).
model:
  mjcf: ../mjcf/auv5_arm4.xml
  site: ee
  q0: [0, 0.5, -1.0, 0]             # rad; the end effector 1.21 m ahead of the COM
vehicle:
  type: floating
  body: auv
  buoyancy:
    volume: 0.14                    # m^3: neutral (140 kg)
    center: [0, 0, 0.1]             # m, vehicle frame: GM = 0.1 m
sim:
  mode: dynamic
  duration: 40          # s: one loop
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: position
target:
  path: circle
  point: [2.2056, 0, -0.4168]       # centre, m: the start (phase pi) is the end effector
  radius: 1.0                       # m
  normal: [0, 0, 1]
  period: 40                        # s per loop (0.16 m/s)
  phase: 3.141592653589793          # rad
controller:
  method: wdls
  damping: 0.02
  gain: 2               # 1/s
  # zeta = [u v w q r | arm_yaw arm_shoulder arm_elbow arm_wrist_roll]
  weights: [2, 2, 2, 50, 5, 1, 1, 1, 1]
  speed_limit: [0.5, 0.5, 0.5, 0.2, 0.3, 1.5, 1.5, 1.5, 1.5]
low_level:
  kv: 40
  ki: 200
  gravity_compensation: false
