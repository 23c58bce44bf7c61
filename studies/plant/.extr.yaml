# Three throwing lanes in the plant cell of cell.yaml, sharing one camera network: lane A is the
# cell's own (a robot at the origin throws 3.6 m along +Y), lane B runs beside it 1.1 m to +X,
# and lane C crosses both, thrown along +X 0.5 m higher. Which cameras to buy from the
# catalogue, how many and where, for 1 mm per frame on every lane: `throwcam network`.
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

launch:   # every lane's, in its own frame (lanes may give their own)
  position_m: [0.0, 0.0, 0.0]
  speed_m_s: 10.5
  azimuth_deg: 0.0
  inclination_deg: 12.0
  jitter: {speed_m_s: 0.2, azimuth_deg: 1.0, inclination_deg: 1.0, drag_coefficient: 0.05}
  throws: 200

capture:
  fps: 60
  frames: 24
  catch_plane_y_m: 3.6

sensor:   # the paper's; each network camera has its catalogue body's and lens's own
  resolution_px: [752, 480]
  pixel_pitch_m: 6.0e-6
  focal_length_m: 6.0e-3
  noise_sigma_dn: 2.0

# A rig calibrated in place with a target board and refined from throws (calibrate-rig):
# centres to 0.3 mm, aims to 0.01 deg (Kalibr reports 0.01-0.05 deg for a board calibration),
# focal lengths to 0.1 %, principal points to 0.3 px, k1 to 0.001 (scaled by each lens's
# distortion class), a hardware trigger; balls sorted to 0.1 mm in radius.
rig:
  extrinsics: {position_sigma_m: 0.0003, angle_sigma_deg: 0.01}
  intrinsics: {focal_sigma: 0.0, principal_point_sigma_px: 0.0,
               distortion_sigma: [0.0, 0.0, 0.0, 0.0, 0.0]}
  time: {trigger: hardware}
  object: {radius_sigma_m: 0.0, out_of_roundness_m: 0.0}
  draws: 10

planner:
  box_min_m: [-2.2, -1.2, -0.5]
  box_max_m: [2.2, 4.6, 1.8]
  keep_out:
    # the robots' cells: solid, so they also block the view
    - {name: thrower-a, min_m: [-0.45, -0.9, -1.0], max_m: [0.45, -0.15, -0.05]}
    - {name: catcher-a, min_m: [-0.5, 3.9, -1.0], max_m: [0.5, 4.7, 0.3]}
    - {name: thrower-b, min_m: [0.65, -0.9, -1.0], max_m: [1.55, -0.15, -0.05]}
    - {name: catcher-b, min_m: [0.6, 3.9, -1.0], max_m: [1.6, 4.7, 0.3]}
    - {name: thrower-c, min_m: [-2.6, 1.35, -1.0], max_m: [-1.85, 2.25, 0.45]}
  objective_throws: 8

network:
  catalogue: ../../data/hardware/catalogue.yaml
  combine: worst
  target_mm: 1.0
  max_cameras: 6
  validate_points: 5
  lanes:
    - {name: A, color_rgb: [230, 80, 60]}
    - {name: B, frame: {origin_m: [1.1, 0.0, 0.0]}, color_rgb: [60, 140, 230]}
    - {name: C, frame: {origin_m: [-1.7, 1.8, 0.5], heading_deg: 90.0}, color_rgb: [90, 190, 90]}

plant_file: cell-plant.yaml
