# The Ball Butler launcher as identified from its 80 recorded throws (generated: throwcam identify
# studies/ballbutler/launcher.yaml --align --flights data/real/jugglebot/ballbutler/session{4,7,8,3_timing}.json,
# then identified.yaml pasted below), for planning its cameras.
name: ballbutler-identified
seed: 1
capture: {fps: 60, frames: 60, catch_plane_y_m: 0.55}   # caught at about the launcher's height, on the way down
# The floor of the recordings: the launcher is 2.24 m above it (the aligned origin's z).
plant: {floor: {z_m: -2.2}}
sensor: {resolution_px: [1280, 1024], pixel_pitch_m: 4.8e-6, focal_length_m: 6.0e-3}
cameras:
  - {name: C1, position_m: [-1.5, -0.5, 0.3], look_at_m: [0, 0.4, 0.2]}
  - {name: C2, position_m: [1.5, -0.5, 0.3], look_at_m: [0, 0.4, 0.2]}
# Identified by throwcam identify from 74 launches of 80 recorded flights (data/real/jugglebot/ballbutler/session4.json, data/real/jugglebot/ballbutler/session7.json, data/real/jugglebot/ballbutler/session8.json, data/real/jugglebot/ballbutler/session3_timing.json).
# Fit residual: median 1.48 mm RMS, worst 2.88 mm. Gravity the flights imply: 9.757 m/s^2 (median; the study's 9.81: a ratio of 0.9946, the capture's length or clock scale).
# The flights were aligned (--align): recording = R_z(-67.39 deg) * study + [-0.8604, -0.2310, 2.2377] m.
# Jitters are uniform half-widths, sqrt(3) x the standard deviation across flights.
launch:
  position_m: [0.0113, -0.0239, -0.0209]
  speed_m_s: 2.7741
  azimuth_deg: 1.631
  inclination_deg: 66.851
  spin_rad_s: [6.719, 6.794, -2.950]   # the lift's axis (the lift's size is object.lift_coefficient)
  jitter:
    speed_m_s: 0.6713
    azimuth_deg: 12.838
    inclination_deg: 8.723
    drag_coefficient: 0.3745
object:
  radius_m: 0.03250   # the study's: C_d and C_L are per its area and mass
  mass_kg: 0.06000
  drag_coefficient: 0.6346
  lift_coefficient: 0.4156
