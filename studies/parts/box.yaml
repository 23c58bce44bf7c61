# A small moulded box part, 40 x 30 x 15 mm of ABS, its three pairs of faces in three colours
# (a symmetric part's faces told apart by colour only up to its half turns), thrown as the
# paper's ball is and watched by its C1, C2 and C3 in the lab. It tumbles. `throwcam simulate`
# flies it as a rigid body; `throwcam check-model` tracks it through the three cameras'
# rendered frames and compares its pose error with the model's.
name: parts-box
seed: 42
plant_file: ../paper/lab.yaml

object:
  mass_kg: 0.0189            # 1050 kg/m^3 x 40 x 30 x 15 mm
  drag_coefficient: 1.05     # on the area it shows the air (a box face-on: 1.05)
  color_rgb: [220, 90, 40]
  shape:
    kind: box
    edges_m: [0.040, 0.030, 0.015]
    face_colors_rgb:         # +x, -x, +y, -y, +z, -z
      - [220, 90, 40]
      - [220, 90, 40]
      - [60, 170, 220]
      - [60, 170, 220]
      - [230, 220, 80]
      - [230, 220, 80]
    attitude_deg: [0.0, 0.0, 0.0]
    attitude_jitter_deg: [30.0, 30.0, 30.0]
    spin_rad_s: [3.0, 6.0, 2.0]      # a tumble about every axis
    spin_jitter_rad_s: [2.0, 2.0, 2.0]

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
  orientation_tolerance_deg: [3.0, 3.0, 3.0]
