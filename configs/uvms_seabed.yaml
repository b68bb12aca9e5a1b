# A UVMS reaching for a target just above the seabed (docs/task_priority.md), kinematic mode:
# the target lies 0.2 m over the sand at z = -2.5 m, lower than the arm reaches from the start,
# so the hull must descend. The vehicle_altitude task (set-based, highest priority) keeps the
# hull's origin at least 1.45 m over the nearest geom straight below it (the seabed, found by a
# ray past the robot's own geoms): the arm reaches down with what the altitude leaves (the hull
# pitches forward by 0.05 rad, the attitude task being below the ee task). Without the task
# (`--set "tasks=[{type: ee}]"`) the hull sinks to 1.43 m over the sand.
model:
  mjcf: ../mjcf/uvms.xml
  site: ee
  q0: [0, 0.6, -1.2, 0.6, 0]        # rad
vehicle:
  type: floating
  body: vehicle
sim:
  mode: kinematic
  duration: 12          # s
  timestep: 0.002       # s
  control_every: 5      # control at 100 Hz
task:
  space: position
target:
  path: static
  point: [1.2, 0.2, -2.3]           # m: 0.2 m over the seabed
tasks:                              # priority order, highest first
  - {type: vehicle_altitude, min: 1.45, margin: 0.2, gain: 1}
  - {type: ee}
  - {type: vehicle_attitude, axes: [roll, pitch], rpy: [0, 0, 0], gain: 1}
controller:
  method: dls
  damping: 0.02
  gain: 1               # 1/s, the ee task
  speed_limit: [0.4, 0.4, 0.4, 0.3, 0.3, 0.3, 1.0, 1.0, 1.0, 1.0, 1.0]
