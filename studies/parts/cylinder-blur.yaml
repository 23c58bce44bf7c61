# The aluminium cylinder of cylinder.yaml seen with a 1 ms exposure: at 11 m/s it moves 11 mm
# and, spinning at 20 rad/s, turns over a degree while the shutter is open. Each frame is the
# average of the part drawn at 8 instants over the exposure, and the pose fit models the same
# blur from the track's own motion (its last two poses).
name: parts-cylinder-blur
seed: 42
plant_file: ../paper/lab.yaml

object:
  mass_kg: 0.0509            # 2700 kg/m^3 x pi (10 mm)^2 x 60 mm
  drag_coefficient: 0.9      # on the area it shows the air (a cylinder across the flow: 0.8-1.2)
  color_rgb: [190, 192, 198]
  shape:
    kind: cylinder
    radius_m: 0.010
    length_m: 0.060
    face_colors_rgb:         # side, +z cap, -z cap: the caps turned matt, the side polished
      - [190, 192, 198]
      - [150, 152, 158]
      - [150, 152, 158]
    attitude_deg: [0.0, 90.0, 0.0]   # its axis across the flight (along x), level
    attitude_jitter_deg: [10.0, 10.0, 10.0]
    spin_rad_s: [1.0, 2.0, 20.0]     # about its own axis, and a little tumble
    spin_jitter_rad_s: [1.0, 1.0, 5.0]

environment:
  gravity_m_s2: 9.81
  air_density_kg_m3: 1.204

launch:
  position_m: [0.0, 0.0, 0.0]
  speed_m_s: 11.0
  azimuth_deg: 0.0
  inclination_deg: 8.0
  spin_rad_s: [0.0, 0.0, 0.0]
  jitter:
    speed_m_s: 0.3
    azimuth_deg: 2.0
    inclination_deg: 2.0
  throws: 10

capture:
  fps: 60
  frames: 17
  catch_plane_y_m: 2.9

sensor:
  resolution_px: [752, 480]
  pixel_pitch_m: 6.0e-6
  focal_length_m: 6.0e-3
  noise_sigma_dn: 2.0

# The part's pose model has no rig budget yet: the exact rig.
rig: ideal

cameras:
  - name: C1
    position_m: [-0.2, -0.5, 0.1]
    look_at_m: [0.0, 0.0, 0.0]
  - name: C2
    position_m: [-0.4, -0.6, 0.2]
    look_at_m: [0.0, 0.0, 0.0]
  - name: C3
    position_m: [0.2, 2.9, 0.2]
    look_at_m: [0.0, 0.0, 0.0]

# The catch: the robot commits after frame 8; its gripper forgives this much (1 sigma).
planner:
  decision_frame: 8
gripper:
  position_tolerance_m: 0.003
  orientation_tolerance_deg: [3.0, 3.0, 180.0]   # its roll about its axis is not weighed

imaging:
  render:
    exposure_s: 0.001
    blur_samples: 8
