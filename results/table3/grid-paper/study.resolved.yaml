# Every parameter of the study after defaults, as throwcam ran it.
name: paper-scene
seed: 42
object:
  radius_m: 0.0322
  mass_kg: 0.056
  drag_coefficient: 0.35
  lift_coefficient: 0.0
  color_rgb: [206, 222, 60]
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
    speed_m_s: 0.001
    azimuth_deg: 0.001
    inclination_deg: 0.001
    spin_rad_s: [0.0, 0.0, 0.0]
    drag_coefficient: 0.0
  throws: 50
capture:
  fps: 60.0
  frames: 17
  catch_plane_y_m: 2.9
sensor:
  resolution_px: [752, 480]
  pixel_pitch_m: 6e-06
  focal_length_m: 0.006
  noise_sigma_dn: 2.0
cameras:
  - name: C1
    position_m: [-0.2, -0.5, 0.1]
    look_at_m: [0.0, 0.0, 0.0]
    roll_deg: 0.0
  - name: C2
    position_m: [-0.4, -0.6, 0.2]
    look_at_m: [0.0, 0.0, 0.0]
    roll_deg: 0.0
  - name: C3
    position_m: [0.2, 2.9, 0.2]
    look_at_m: [0.0, 0.0, 0.0]
    roll_deg: 0.0
  - name: C4
    position_m: [0.1, 3.0, 0.4]
    look_at_m: [0.0, 0.0, 0.0]
    roll_deg: 0.0
imaging:
  render:
    supersampling: 4
    exposure_s: 0.0
    blur_samples: 8
    ambient: 0.6
    light_direction: [0.3, -0.4, 1.0]
    background: generated
  detector:
    method: refined
    refinement: edge_ellipse
    change_threshold_dn: 30.0
    median_kernel_px: 5
    min_radius_px: 1.5
    max_radius_px: 200.0
    min_area_px: 5
  reconstruction: fused
  noise_model:
    radius_px:
      - 5.766
      - 6.902
      - 9.781
      - 13.855
      - 19.604
      - 27.664
      - 39.253
      - 55.137
      - 77.51
      - 102.864
    sigma_center_px:
      - 0.00584
      - 0.00548
      - 0.00441
      - 0.00379
      - 0.00317
      - 0.00268
      - 0.00221
      - 0.00183
      - 0.00176
      - 0.00197
    sigma_radius_px:
      - 0.00482
      - 0.00468
      - 0.00366
      - 0.00291
      - 0.0024
      - 0.00201
      - 0.00164
      - 0.00134
      - 0.00128
      - 0.00138
    bias_radius_px:
      - 7e-05
      - -0.00011
      - -4e-05
      - -3e-05
      - -0.0
      - -8e-05
      - -1e-05
      - -3e-05
      - -0.00013
      - -0.00032
    min_radius_px: 1.5
    border_margin_px: 1.5
planner:
  box_min_m: [-1.5, -0.5, -0.5]
  box_max_m: [1.5, 3.5, 1.5]
  keep_out:
    []
  flight_clearance_m: 0.15
  catch_clearance_m: 0.3
  min_visible_frames: 1
  aim: launch
  lost_frame_penalty_mm: 1000.0
  objective_throws: 10
  view_margin_px: 8.0
prediction:
  observed_frames: 12
  predicted_frames: 5
  throws: 3000
  validation_fraction: 0.1
  test_sets:
    - 100
    - 200
    - 500
    - 1000
  sensor: image
  cameras:
    []
  knn_neighbours: 5
  bilstm:
    units: 50
    max_epochs: 300
    patience: 30
    batch_size: 32
    learning_rate: 0.001
    threads: 1
  physics:
    drag: fit
    max_iterations: 30
