# The robot bridge (robot_bridge/, flatslide/robot_config.h). Frames: "table"
# is the simulator's (origin at the table centre, z up, 0 on the surface);
# "base" is the UR3's base frame. Metres, radians, seconds.
table_in_base:                 # the table frame's origin and yaw in the base frame (calibration): p_base = Rz(yaw) p_table + (x, y, z)
  x: 0.0                       # m
  y: 0.24                      # m, the simulator's robot base sits 0.24 m behind the table centre
  z: 0.0                       # m, the table surface in the base frame
  yaw: 0.0                     # rad
perception:
  camera:                      # the top camera (calibration: OpenCV's pinhole + 5 distortion coefficients)
    width: 1600                # px
    height: 1200               # px
    fx: 2000                   # px, focal lengths
    fy: 2000
    cx: 799.5                  # px, principal point (pixel centres at integers)
    cy: 599.5
    distortion: [0, 0, 0, 0, 0]  # k1, k2, p1, p2, k3
    position: [0.0, 0.0, 0.8]  # m, the camera centre, table frame
    rotation: [3.14159265358979, 0.0, 0.0]  # rad, axis-angle of the camera frame (x right, y down, z out) in the table frame: looking down
  max_table_rms: 0.003         # m, largest residual of the table-tag homography (refit every frame)
  settle: 0.5                  # s, wait after a slide before the next image
motion:                        # a slide as tool moves: approach, descend, drag, lift, retreat
  approach_height: 0.03        # m, above the object's top before and after the drag
  press_depth: 0.004           # m, commanded below the object's top while dragging
  move_speed: 0.1              # m/s, approach, descent, lift, retreat
  move_accel: 0.5              # m/s^2
  drag_speed: 0.05             # m/s
  drag_accel: 0.5              # m/s^2
  retreat: [0.0, -0.21, 0.15]  # m, table frame: where the tool waits between slides
  tool_rotation: [3.14159265358979, 0.0, 0.0]  # rad, base frame axis-angle: tool z down
limits:                        # checked before every command; a command breaking one is never sent
  box_x: [-0.22, 0.22]         # m, table frame: the table plus 2 cm
  box_y: [-0.23, 0.18]         # m, table frame: the table plus 2 cm, and the strip toward the base
  z_min: -0.002                # m, lowest tool z, table frame
  z_max: 0.25                  # m, highest tool z, table frame
  max_speed: 0.25              # m/s, tool speed cap
  max_accel: 1.2               # m/s^2, tool acceleration cap
  max_press_depth: 0.008       # m, deepest press below the slid object's top
  reach: 0.48                  # m, farthest tool point from the base's z axis
  state_timeout: 0.1           # s, the watchdog stops the arm when the state stream is silent this long
  max_deviation: 0.01          # m, ... or when the actual tool strays this far from its move
host: "192.168.1.10"           # the UR controller
script_port: 30002             # secondary interface: URScript in
state_port: 30003              # real-time interface: state out (125 Hz on CB3)
