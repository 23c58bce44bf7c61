# A second scene, for checking that plans hold beyond the paper's: a shorter, steeper throw
# with some aim in it (2.5 degrees to the side), real launch jitter, and a larger sensor
# with a longer lens. The paper's lab stands around it.
name: second-scene
seed: 1

object:
  radius_m: 0.0322
  mass_kg: 0.056
  drag_coefficient: 0.35
  color_rgb: [206, 222, 60]

launch:
  position_m: [0.1, 0.0, 0.05]
  speed_m_s: 9.6
  azimuth_deg: 2.5
  inclination_deg: 11.0
  jitter:
    speed_m_s: 0.15
    azimuth_deg: 0.5
    inclination_deg: 0.5
  throws: 50

capture:
  fps: 60
  frames: 17
  catch_plane_y_m: 2.6

sensor:
  resolution_px: [1024, 768]
  pixel_pitch_m: 4.8e-6
  focal_length_m: 8.0e-3
  noise_sigma_dn: 2.0

cameras:                     # placed as the paper placed its own, aimed at the launch point
  - name: C1
    position_m: [-0.1, -0.5, 0.15]
    look_at_m: [0.1, 0.0, 0.05]
  - name: C2
    position_m: [-0.3, -0.6, 0.25]
    look_at_m: [0.1, 0.0, 0.05]
  - name: C3
    position_m: [0.35, 2.7, 0.25]
    look_at_m: [0.1, 0.0, 0.05]
  - name: C4
    position_m: [0.25, 2.8, 0.45]
    look_at_m: [0.1, 0.0, 0.05]

plant_file: ../paper/lab.yaml
