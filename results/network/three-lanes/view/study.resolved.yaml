# Every parameter of the study after defaults, as throwcam ran it.
name: three-lanes
seed: 7
object:
  radius_m: 0.0322
  mass_kg: 0.056
  drag_coefficient: 0.5
  lift_coefficient: 0.0
  color_rgb: [206, 222, 60]
environment:
  gravity_m_s2: 9.81
  air_density_kg_m3: 1.204
launch:
  position_m: [0.0, 0.0, 0.0]
  speed_m_s: 10.5
  azimuth_deg: 0.0
  inclination_deg: 12.0
  spin_rad_s: [0.0, 0.0, 0.0]
  jitter:
    speed_m_s: 0.2
    azimuth_deg: 1.0
    inclination_deg: 1.0
    spin_rad_s: [0.0, 0.0, 0.0]
    drag_coefficient: 0.05
  throws: 200
capture:
  fps: 60.0
  frames: 24
  catch_plane_y_m: 3.6
sensor:
  resolution_px: [752, 480]
  pixel_pitch_m: 6e-06
  focal_length_m: 0.006
  noise_sigma_dn: 2.0
cameras:
  []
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
rig:
  extrinsics:
    position_sigma_m: 3e-04
    angle_sigma_deg: 0.01
  intrinsics:
    focal_sigma: 0.001
    principal_point_sigma_px: 0.3
    distortion_sigma:
      - 0.001
      - 0.0
      - 1e-04
      - 1e-04
      - 0.0
  time:
    trigger: hardware
    readout_s: 0.0
  object:
    radius_sigma_m: 1e-04
    out_of_roundness_m: 5e-05
  cameras:
    - name: N1
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: N2
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: N3
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: N4
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: N5
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F2-N1
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F2-N2
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F3-N1
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F3-N2
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F3-N3
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F4-N1
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F4-N2
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F4-N3
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F4-N4
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F5-N1
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F5-N2
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F5-N3
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F5-N4
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F5-N5
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F6-N1
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F6-N2
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F6-N3
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F6-N4
      distortion_sigma:
        - 0.002
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
    - name: F6-N5
      distortion_sigma:
        - 5e-04
        - 0.0
        - 1e-04
        - 1e-04
        - 0.0
      readout_s: 0.0
  draws: 10
planner:
  box_min_m: [-2.2, -1.2, -0.5]
  box_max_m: [2.2, 4.6, 1.8]
  keep_out:
    - name: thrower-a
      min_m: [-0.45, -0.9, -1.0]
      max_m: [0.45, -0.15, -0.05]
      occludes: true
    - name: catcher-a
      min_m: [-0.5, 3.9, -1.0]
      max_m: [0.5, 4.7, 0.3]
      occludes: true
    - name: thrower-b
      min_m: [0.65, -0.9, -1.0]
      max_m: [1.55, -0.15, -0.05]
      occludes: true
    - name: catcher-b
      min_m: [0.6, 3.9, -1.0]
      max_m: [1.6, 4.7, 0.3]
      occludes: true
    - name: thrower-c
      min_m: [-2.6, 1.35, -1.0]
      max_m: [-1.85, 2.25, 0.45]
      occludes: true
  flight_clearance_m: 0.15
  catch_clearance_m: 0.3
  camera_spacing_m: 0.1
  min_visible_frames: 1
  aim: launch
  lost_frame_penalty_mm: 1000.0
  objective_throws: 8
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
    color_rgb: [118, 120, 124]
    texture:
      pattern: checker
      scale_m: 1.0
      color2_rgb: [108, 110, 114]
      file: ""
  walls:
    distance_m: 7.0
    height_m: 6.0
    color_rgb: [160, 162, 158]
  boxes:
    - name: rack-1
      center_m: [2.4, 1.0, 0.0]
      size_m: [0.6, 1.8, 2.0]
      yaw_deg: 0.0
      color_rgb: [200, 90, 40]
      texture:
        pattern: stripes
        scale_m: 0.45
        color2_rgb: [70, 75, 85]
        file: ""
    - name: rack-2
      center_m: [2.4, 3.2, 0.0]
      size_m: [0.6, 1.8, 2.0]
      yaw_deg: 0.0
      color_rgb: [200, 90, 40]
      texture:
        pattern: stripes
        scale_m: 0.45
        color2_rgb: [70, 75, 85]
        file: ""
    - name: rack-3
      center_m: [-2.6, 2.0, 0.2]
      size_m: [0.6, 3.0, 2.4]
      yaw_deg: 0.0
      color_rgb: [60, 90, 150]
      texture:
        pattern: stripes
        scale_m: 0.6
        color2_rgb: [180, 180, 176]
        file: ""
    - name: conveyor
      center_m: [-1.3, 1.8, -0.62]
      size_m: [0.5, 5.0, 0.76]
      yaw_deg: 0.0
      color_rgb: [50, 52, 58]
      texture:
        pattern: stripes
        scale_m: 0.2
        color2_rgb: [90, 92, 98]
        file: ""
    - name: crate-yellow-1
      center_m: [-1.3, 1.2, -0.09]
      size_m: [0.4, 0.4, 0.3]
      yaw_deg: 8.0
      color_rgb: [204, 218, 64]
    - name: crate-yellow-2
      center_m: [1.6, 2.5, -0.75]
      size_m: [0.5, 0.5, 0.5]
      yaw_deg: -12.0
      color_rgb: [198, 214, 58]
    - name: crate-yellow-3
      center_m: [0.9, 5.4, -0.55]
      size_m: [0.6, 0.6, 0.9]
      yaw_deg: 0.0
      color_rgb: [210, 224, 66]
    - name: cardboard-1
      center_m: [-1.3, 2.6, -0.1]
      size_m: [0.45, 0.35, 0.3]
      yaw_deg: 20.0
      color_rgb: [176, 132, 84]
    - name: cardboard-2
      center_m: [1.5, -1.2, -0.65]
      size_m: [0.6, 0.5, 0.7]
      yaw_deg: 0.0
      color_rgb: [160, 120, 76]
    - name: window-1
      center_m: [-2.5, 6.95, 1.6]
      size_m: [2.0, 0.05, 1.6]
      yaw_deg: 0.0
      color_rgb: [232, 238, 244]
    - name: window-2
      center_m: [0.5, 6.95, 1.6]
      size_m: [2.0, 0.05, 1.6]
      yaw_deg: 0.0
      color_rgb: [232, 238, 244]
    - name: window-3
      center_m: [3.5, 6.95, 1.6]
      size_m: [2.0, 0.05, 1.6]
      yaw_deg: 0.0
      color_rgb: [232, 238, 244]
  cylinders:
    - name: pillar
      base_m: [-2.2, -2.5, -1.0]
      radius_m: 0.25
      height_m: 7.0
      color_rgb: [150, 150, 150]
    - name: catcher-arm
      base_m: [0.0, 4.3, 0.3]
      radius_m: 0.12
      height_m: 0.5
      color_rgb: [230, 120, 30]
  meshes:
    []
plant_file: ""
network:
  catalogue: ../../data/hardware/catalogue.yaml
  prices:
    []
  lanes:
    - name: A
      frame:
        origin_m: [0.0, 0.0, 0.0]
        heading_deg: 0.0
      weight: 1.0
      color_rgb: [230, 80, 60]
    - name: B
      frame:
        origin_m: [1.1, 0.0, 0.0]
        heading_deg: 0.0
      weight: 1.0
      color_rgb: [60, 140, 230]
    - name: C
      frame:
        origin_m: [-1.7, 1.8, 0.5]
        heading_deg: 90.0
      weight: 1.0
      color_rgb: [90, 190, 90]
  combine: worst
  max_cameras: 6
  target_mm: 1.0
  validate_points: 5
