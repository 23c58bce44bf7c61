# A throwing cell of a plant: a robot at the origin throws a tennis ball 3.6 m to a catching
# robot across an aisle. Racks along the aisle hide part of the flight from some places,
# a conveyor runs beside it, the hall's far wall has windows, and crates of the ball's own hue
# stand about. Cameras are planned here (throwcam plan), not given; the two listed are where a
# first guess would put them.
name: plant-cell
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
  jitter: {speed_m_s: 0.2, azimuth_deg: 1.0, inclination_deg: 1.0, drag_coefficient: 0.05}
  throws: 40

capture:
  fps: 60
  frames: 24
  catch_plane_y_m: 3.6

sensor:
  resolution_px: [752, 480]
  pixel_pitch_m: 6.0e-6
  focal_length_m: 6.0e-3
  noise_sigma_dn: 2.0

cameras:
  - name: behind
    position_m: [-0.3, -0.8, 0.4]
    look_at_m: [0.0, 1.8, 0.1]
  - name: aisle
    position_m: [1.2, 1.8, 0.9]
    look_at_m: [0.0, 1.8, 0.1]

planner:
  box_min_m: [-2.0, -1.2, -0.5]
  box_max_m: [2.0, 4.6, 1.8]
  keep_out:
    # the robots' cells: solid, so they also block the view
    - {name: thrower, min_m: [-0.45, -0.9, -1.0], max_m: [0.45, -0.15, -0.05]}
    - {name: catcher, min_m: [-0.5, 3.9, -1.0], max_m: [0.5, 4.7, 0.3]}
  objective_throws: 12

plant_file: cell-plant.yaml   # the cell as a 3-D plant, shared with cell-mounts.yaml
