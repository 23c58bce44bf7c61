# Every parameter of the study after defaults, as throwcam ran it.
name: parts-bracket
seed: 42
object:
  shape:
    kind: mesh
    radius_m: 0.0
    length_m: 0.0
    edges_m: [0.0, 0.0, 0.0]
    file: bracket.obj
    scale: 0.001
    face_colors_rgb:
      []
    attitude_deg: [0.0, 0.0, 0.0]
    attitude_jitter_deg: [20.0, 20.0, 20.0]
    spin_rad_s: [2.0, 8.0, 1.0]
    spin_jitter_rad_s: [1.0, 1.0, 1.0]
  mass_kg: 0.0589
  drag_coefficient: 1.1
  lift_coefficient: 0.0
  color_rgb: [120, 124, 130]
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
    spin_rad_s: [0.0, 0.0, 0.0]
    drag_coefficient: 0.0
  throws: 4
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
imaging:
  render:
    supersampling: 4
    exposure_s: 0.0
    blur_samples: 8
    ambient: 0.6
    light_direction: [0.3, -0.4, 1.0]
    background: plant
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
      - 5.805
      - 7.02
      - 9.907
      - 13.962
      - 19.535
      - 27.654
      - 38.931
      - 55.152
      - 77.538
      - 102.766
    sigma_center_px:
      - 0.00816
      - 0.007
      - 0.00573
      - 0.0049
      - 0.00417
      - 0.00354
      - 0.00306
      - 0.0026
      - 0.00253
      - 0.00294
    sigma_radius_px:
      - 0.00569
      - 0.00555
      - 0.00454
      - 0.00381
      - 0.00312
      - 0.00267
      - 0.00223
      - 0.00192
      - 0.00179
      - 0.002
    bias_radius_px:
      - 0.00013
      - 3e-05
      - 7e-05
      - -1e-05
      - -1e-05
      - -6e-05
      - 1e-05
      - 2e-05
      - 0.00017
      - 0.00066
    min_radius_px: 1.5
    border_margin_px: 1.5
    reference_noise_dn: 2.0
    reference_contrast_dn: 65.4
    brightness_sigma_center_px: 0.037
    brightness_sigma_radius_px: 0.129
    detection_share:
      - 0.0
      - 0.125
      - 0.375
      - 0.5
      - 0.625
      - 0.75
      - 0.875
      - 1.0
    detection_probability:
      - 0.0
      - 0.0
      - 0.0
      - 0.394
      - 0.967
      - 1.0
      - 1.0
      - 1.0
    off_axis_deg:
      []
    off_axis_factor:
      []
    max_off_axis_deg: 90.0
rig: ideal
planner:
  box_min_m: [-1.5, -0.5, -0.5]
  box_max_m: [1.5, 3.5, 1.5]
  keep_out:
    []
  flight_clearance_m: 0.15
  catch_clearance_m: 0.3
  camera_spacing_m: 0.1
  min_visible_frames: 1
  aim: launch
  lost_frame_penalty_mm: 1000.0
  objective_throws: 10
  plan_for_spread: true
  view_margin_px: 8.0
  objective: trajectory
  decision_frame: 8
  pose_tolerance:
    position_m: 0.01
    angle_deg: 0.5
  mounts:
    []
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
plant:
  floor:
    z_m: -1.0
    color_rgb: [128, 128, 132]
    texture:
      pattern: checker
      scale_m: 0.5
      color2_rgb: [116, 117, 122]
      file: ""
  walls:
    distance_m: 5.0
    height_m: 3.5
    color_rgb: [172, 170, 162]
  boxes:
    - name: launcher-stand
      center_m: [0.0, -0.2, -0.55]
      size_m: [0.4, 0.6, 0.9]
      yaw_deg: 0.0
      color_rgb: [70, 80, 95]
    - name: launcher
      center_m: [0.0, -0.25, -0.07]
      size_m: [0.12, 0.4, 0.06]
      yaw_deg: 0.0
      color_rgb: [40, 44, 52]
    - name: table-left
      center_m: [-2.3, 1.5, -0.625]
      size_m: [0.8, 3.0, 0.75]
      yaw_deg: 0.0
      color_rgb: [150, 112, 72]
    - name: table-right
      center_m: [2.3, 1.5, -0.625]
      size_m: [0.8, 3.0, 0.75]
      yaw_deg: 0.0
      color_rgb: [150, 112, 72]
    - name: box-1
      center_m: [-2.4, 0.6, -0.1]
      size_m: [0.4, 0.3, 0.3]
      yaw_deg: 10.0
      color_rgb: [176, 132, 84]
    - name: box-2
      center_m: [-2.2, 2.3, -0.05]
      size_m: [0.35, 0.45, 0.4]
      yaw_deg: -20.0
      color_rgb: [160, 118, 74]
    - name: crate-yellow
      center_m: [2.35, 1.1, -0.1]
      size_m: [0.4, 0.4, 0.3]
      yaw_deg: 15.0
      color_rgb: [200, 214, 62]
    - name: box-3
      center_m: [2.2, 2.6, -0.08]
      size_m: [0.45, 0.35, 0.35]
      yaw_deg: 0.0
      color_rgb: [60, 92, 160]
    - name: shelving
      center_m: [0.0, -3.0, 0.0]
      size_m: [3.0, 0.5, 2.0]
      yaw_deg: 0.0
      color_rgb: [190, 96, 40]
      texture:
        pattern: stripes
        scale_m: 0.4
        color2_rgb: [90, 90, 96]
        file: ""
    - name: whiteboard
      center_m: [4.95, 1.0, 0.4]
      size_m: [0.05, 2.4, 1.2]
      yaw_deg: 0.0
      color_rgb: [236, 238, 240]
    - name: cabinet
      center_m: [-4.6, -1.5, 0.0]
      size_m: [0.6, 1.2, 2.0]
      yaw_deg: 0.0
      color_rgb: [120, 128, 136]
  cylinders:
    - name: catcher-base
      base_m: [0.0, 3.6, -1.0]
      radius_m: 0.2
      height_m: 0.75
      color_rgb: [230, 120, 30]
  meshes:
    []
plant_file: ""
network:
  catalogue: ""
  prices:
    []
  lanes:
    []
  combine: worst
  max_cameras: 6
  validate_points: 5
gripper:
  position_tolerance_m: 0.003
  orientation_tolerance_deg: [3.0, 3.0, 3.0]
