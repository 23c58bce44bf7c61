# An L-shaped steel bracket from a mesh file (bracket.obj, millimetres): its mass properties
# are the mesh's own (its volume, centre of mass and inertia at steel's density), and it flies
# as a rigid body tumbling about its three unequal axes. It is not convex: seen from most sides
# one leg hides part of the other, and the cameras draw exactly what each triangle shows.
# `throwcam simulate` flies it; `throwcam check-model` tracks it through the three cameras'
# rendered frames; `throwcam plan` places them for its catch pose.
name: parts-bracket
seed: 42
plant_file: ../paper/lab.yaml

object:
  mass_kg: 0.0589            # 7850 kg/m^3 x 7500 mm^3
  drag_coefficient: 1.1      # on the area it shows the air
  color_rgb: [120, 124, 130]
  shape:
    kind: mesh
    file: bracket.obj
    scale: 0.001             # the file is in millimetres
    attitude_jitter_deg: [20.0, 20.0, 20.0]
    spin_rad_s: [2.0, 8.0, 1.0]      # near its intermediate axis: it flips
    spin_jitter_rad_s: [1.0, 1.0, 1.0]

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
