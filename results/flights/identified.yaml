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
prediction:
  # The flight model's error field where these flights went (written beside this fragment;
  # the path is relative to the study it goes into). Each half of the flights corrected by
  # the other half's field: fit residual 1.68 -> 0.95 mm RMS.
  model_error: model_error.csv
