# TurtleBot 2 on a Kobuki base, modelled from primitive shapes (pybullet_data ships no TurtleBot).
# Every dimension the simulator uses comes from this file.
name: TurtleBot 2 (Kobuki base)
base:
  radius: 0.176        # m
  height: 0.09         # m, the Kobuki shell
  mass: 2.4            # kg
  clearance: 0.012     # m between floor and shell
wheels:
  radius: 0.035        # m
  separation: 0.23     # m, centre to centre
  width: 0.021         # m
  mass: 0.1            # kg each
casters:
  radius: 0.017        # m, a front and a rear ball caster
  offset: 0.115        # m from the centre along x
deck:
  height: 0.42         # m, top of the plates above the floor
  radius: 0.16         # m
  mass: 1.5            # kg
limits:
  max_speed: 0.7              # m/s
  max_angular_speed: 3.0      # rad/s
  max_acceleration: 1.0       # m/s^2
  max_angular_acceleration: 4.0  # rad/s^2
camera:
  fov: 60              # degrees, vertical field of view
  width: 96            # pixels of the sensing image (segmentation for Visible; kept small: it is rendered in software)
  height: 72           # pixels
  photo_width: 320     # pixels of a Photo()
  photo_height: 240
  mount_height: 0.45   # m above the floor
  mount_forward: 0.16  # m ahead of the centre (the deck's front edge)
  tilt: -12            # degrees (negative looks down)
  near: 0.05           # m
  far: 8.0             # m
  visible_min_pixels: 12     # a landmark is Visible when it covers at least this many pixels (~0.2% of the image)
  visible_max_range: 6.0     # m, and is at most this far away
