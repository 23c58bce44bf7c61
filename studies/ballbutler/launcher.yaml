# The Ball Butler launcher of the Jugglebot project (data/real/jugglebot, MIT): the study that
# `throwcam identify` fits its recorded throws with. The ball's size and mass are not in the
# data's documentation: a 65 mm, 60 g ball is assumed, so the identified C_d and C_L are per
# its area and mass. The launch below is a placeholder that identify replaces (identified.yaml).
name: ballbutler
seed: 1
object: {radius_m: 0.0325, mass_kg: 0.06, drag_coefficient: 0.5}
launch: {position_m: [0, 0, 0], speed_m_s: 2.8, azimuth_deg: 0, inclination_deg: 67, throws: 20}
capture: {fps: 60, frames: 60, catch_plane_y_m: 0.8}
# The floor of the recordings: the launcher is 2.24 m above it (the aligned origin's z).
plant: {floor: {z_m: -2.2}}
sensor: {resolution_px: [1280, 1024], pixel_pitch_m: 4.8e-6, focal_length_m: 6.0e-3}
cameras:
  - {name: C1, position_m: [-1.5, -0.5, 0.3], look_at_m: [0, 0.4, 0.2]}
  - {name: C2, position_m: [1.5, -0.5, 0.3], look_at_m: [0, 0.4, 0.2]}
