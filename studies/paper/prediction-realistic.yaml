# Catch-point prediction in a realistic regime: throws vary +/-0.3 m/s and +/-2 degrees in
# both angles, carry up to +/-5 rad/s of spin per axis (with a small Magnus lift the
# predictors do not model), and their drag coefficient varies 0.35-0.55 (the paper's value to
# free-flight measurements). Observed by C1 + C3 + C4 through the image pipeline. The catch
# plane is moved to y = 3.1 m so that the fastest throws still give 17 frames.
name: prediction-realistic
seed: 42
plant_file: lab.yaml     # the lab as a 3-D plant, shared by the paper's studies

object:                      # the thrown sphere
  radius_m: 0.0322
  mass_kg: 0.056
  drag_coefficient: 0.45    # jittered by +/-0.1 below
  lift_coefficient: 0.02     # Magnus lift of the spin below
  color_rgb: [206, 222, 60]  # tennis-ball yellow

environment:
  gravity_m_s2: 9.81
  air_density_kg_m3: 1.204

launch:
  position_m: [0.0, 0.0, 0.0]
  speed_m_s: 11.0
  azimuth_deg: 0.0           # heading in the X-Y plane from +Y toward +X
  inclination_deg: 8.0       # above the X-Y plane
  spin_rad_s: [0.0, 0.0, 0.0]
  jitter:                    # each throw draws uniformly within ± these
    speed_m_s: 0.3
    azimuth_deg: 2.0
    inclination_deg: 2.0
    spin_rad_s: [5.0, 5.0, 5.0]
    drag_coefficient: 0.1
  throws: 50

capture:
  fps: 60
  frames: 17                 # at most; frame k is taken at t = k / fps
  catch_plane_y_m: 3.1       # the flight ends where the ball crosses this plane

sensor:                      # shared by all cameras unless a camera names its own
  resolution_px: [752, 480]
  pixel_pitch_m: 6.0e-6
  focal_length_m: 6.0e-3
  noise_sigma_dn: 2.0        # Gaussian sensor noise, in 8-bit grey levels

cameras:                     # Table 3 of the paper, each aimed at the launch point
  - name: C1
    position_m: [-0.2, -0.5, 0.1]
    look_at_m: [0.0, 0.0, 0.0]
  - name: C2
    position_m: [-0.4, -0.6, 0.2]
    look_at_m: [0.0, 0.0, 0.0]
  - name: C3
    position_m: [0.2, 2.9, 0.2]
    look_at_m: [0.0, 0.0, 0.0]
  - name: C4
    position_m: [0.1, 3.0, 0.4]
    look_at_m: [0.0, 0.0, 0.0]

# The real rig: how far the true rig may lie from this file's (throwcam params, rig.*). The
# paper's cameras are IDS UI-1220RE-M-GL (IDS's datasheet: global shutter, USB 2.0, an
# opto-isolated trigger input), triggered together; calibration and ball as throwcam's defaults
# (a good board calibration; the ITF's tennis ball). `rig: ideal` is the exact rig.
rig:
  time:
    trigger: hardware          # one trigger for all cameras: 1 us
    readout_s: 0               # global shutter

prediction:
  observed_frames: 12        # 200 ms at 60 fps
  predicted_frames: 5        # the last 83 ms
  throws: 3000               # training + validation, as in the paper
  validation_fraction: 0.1
  test_sets: [100, 200, 500, 1000]   # the paper's Fig. 24
  sensor: image
  cameras: [C1, C3, C4]
