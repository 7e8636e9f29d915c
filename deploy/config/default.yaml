# flatslide default configuration. Every key is optional: an absent key keeps
# the value shown here. Reference (types, ranges): docs/config.md.
# Frames: the table frame (origin at the table-top centre, x along the
# table's length, y across, z up). Lengths in metres, angles in radians.

seed: 1                        # base seed of every random stream in a run

physics:                       # MuJoCo simulation
  timestep: 0.005              # s, integration step; 0.001 is the accuracy reference
  solver_iterations: 20        # count, Newton solver iterations per step
  solver_tolerance: 1.0e-06    # unitless, solver early-exit tolerance (0 = run all iterations)
  sleep_far_objects: true      # bool, freeze objects away from the pusher
  vertex_table_contacts: true  # bool, objects away from the table edges touch it at their corners only (same contacts, half as many)
  wake_distance: 0.01          # m, a sleeping object wakes when anything awake comes this close to its footprint
  table_friction: 0.4          # unitless, object-table sliding friction coefficient
  pad_friction: 1.2            # unitless, rubber pad on object tops friction coefficient
  nconmax: 250                 # count, MuJoCo 2.2 contact buffer size
  njmax: 750                   # count, MuJoCo 2.2 constraint rows

pusher:                        # rubber pad on x/y/z slide joints, PD-controlled
  pad_size: 0.02               # m, side of the square pad
  pad_height: 0.01             # m, pad thickness
  press_force: 5.0             # N, downward force on the object top while dragging
  drag_speed: 0.1              # m/s, cruise speed of the trapezoidal drag profile
  drag_accel: 1.0              # m/s^2, acceleration of the drag profile
  kp: 3000.0                   # N/m, x/y stiffness toward the reference
  damping: 77.0                # N s/m, x/y joint damping
  hold_time: 0.03              # s, pause before and after the drag
  settle_speed: 0.002          # m/s, objects count as still below this speed
  settle_spin: 0.05            # rad/s, ... and below this angular speed
  settle_hold: 0.03            # s, still for this long ends settling
  settle_cap: 1.5              # s, settling ends here regardless

workspace:                     # robot and camera placement, table frame
  robot_base: [0.0, -0.24]     # m, [x, y] of the UR3 base axis on the table plane
  reach_radius: 0.5            # m, UR3 reach from its base
  reach_margin: 0.02           # m, kept free inside the reach
  camera_region: {x_min: -0.25, x_max: 0.25, y_min: -0.21, y_max: 0.21}  # m, area the camera (global masks) sees

primitive:                     # bounds of the sliding primitive (k, d, theta)
  d_min: 0.01                  # m, shortest drag distance (no zero-length slides)
  d_max: 0.15                  # m, longest drag distance
  keep_on_table: true          # bool, table guard: a drag ends edge_margin inside every table edge (docs/simulation.md)
  edge_margin: 0.006           # m, the guard's distance of the pad path's end from each edge
  guard_shoved: true           # bool, the guard also keeps the objects a slide shoves on the table (straight-push model)

task:                          # success judgement
  min_overhang_fraction: 0.2   # fraction of footprint area beyond a graspable edge for a grasp
  com_margin: 0.005            # m, centre of mass at least this far inside the table
  max_steps: 15                # count, actions per episode before failure

reward:                        # r = r_sparse + extra_weight * r_e + r_fall + r_shape
  sparse: true                 # bool, -1 per step unless the step succeeds
  extra: true                  # bool, add the extra reward r_e = n_t / n_0
  extra_reading: own_goal      # own_goal (ours: each other target's distance to its own goal) | toward_t1 (the paper's text: to T1's goal position; flatslide/task.h)
  extra_weight: 1.0            # unitless, weight of the extra reward
  fall_penalty: 15.0           # reward units, -fall_penalty on the step an object falls (0 = off)
  shaping_weight: 5.0          # reward per m, potential-based shaping on target goal distances (0 = off)
  shaping_cap: 0.5             # m, goal distance counted at most (and for a fallen target)

table:                         # the table top, centred on the table frame
  size_x: 0.4                  # m, length along x
  size_y: 0.32                 # m, width along y
  graspable_edges: [x_max, y_max]  # edge names (x_min, x_max, y_min, y_max) the robot can grasp past

scenes:                        # random scene generator
  shapes: [triangle_equilateral, triangle_right, triangle_isosceles, rectangle, disc]  # shape families drawn uniformly
  size_min: 0.04               # m, smallest size_a / size_b drawn
  size_max: 0.1                # m, largest size_a / size_b drawn
  thickness_min: 0.01          # m, thinnest object drawn
  thickness_max: 0.02          # m, thickest object drawn
  min_gap: 0.005               # m, clearance between object footprints
  edge_clearance: 0.02         # m, footprints stay this far inside the table
  max_attempts: 5000           # count, placement tries per scene before giving up
