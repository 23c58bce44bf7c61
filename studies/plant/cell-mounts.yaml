# The throwing cell of cell.yaml, with cameras restricted to where a plant can mount them: the
# tops of two racks, a ceiling rail over the aisle, the pillar and a post by the catching robot.
# throwcam plan searches over these surfaces (and the aim), not over a box.
name: plant-cell-mounts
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
  aim: free                 # a mounted camera is aimed where it sees most
  mounts:
    # the racks' aisle edges, on posts up to 0.5 m above their tops
    - {name: rack-1-top, corner_m: [2.1, 0.15, 1.1], edge_u_m: [0, 1.7, 0], edge_v_m: [0, 0, 0.5]}
    - {name: rack-3-top, corner_m: [-2.3, 0.55, 1.5], edge_u_m: [0, 2.9, 0], edge_v_m: [0, 0, 0.5]}
    - {name: ceiling-rail, corner_m: [-1.5, -0.5, 2.2], edge_u_m: [3.0, 0, 0], edge_v_m: [0, 4.5, 0]}
    - {name: pillar, kind: pole, base_m: [-2.0, -2.3, -0.5], top_m: [-2.0, -2.3, 2.5]}
    - {name: catcher-post, kind: pole, base_m: [0.9, 4.2, -0.5], top_m: [0.9, 4.2, 1.8]}

plant_file: cell-plant.yaml   # the cell as a 3-D plant, shared with cell.yaml
