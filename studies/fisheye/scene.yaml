# The paper's throw watched through 180-degree fisheye lenses (equidistant, r = f theta) on a
# 1920x1200 sensor: the image circle's radius is 600 px, so f = 600 / (pi / 2) = 382 px
# (1.146 mm at 3 um pitch). The throws vary (+/-0.3 m/s, +/-2 degrees) as in model-check.yaml.
name: fisheye-scene
seed: 42
plant_file: ../paper/lab.yaml

object:                      # the thrown sphere
  radius_m: 0.0322
  mass_kg: 0.056
  drag_coefficient: 0.35
  lift_coefficient: 0.0      # Magnus lift; 0 = spin has no effect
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
  throws: 20

capture:
  fps: 60
  frames: 17                 # at most; frame k is taken at t = k / fps
  catch_plane_y_m: 2.9       # the flight ends where the ball crosses this plane

sensor:                      # one 180-degree fisheye camera model for all
  resolution_px: [1920, 1200]
  pixel_pitch_m: 3.0e-6
  focal_length_m: 1.146e-3   # 382 px: 90 degrees off axis at 600 px, the image's half height
  lens: equidistant
  noise_sigma_dn: 2.0

cameras:                     # the paper's Table 3 positions, each aimed at the launch point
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

# The noise of the image pipeline through this lens, measured by
#   throwcam calibrate-noise studies/fisheye/scene.yaml --samples 4000
# (the default table holds for the paper's 752x480 pinhole). Beyond 45 degrees off the axis
# the detector measures 1.5-3 times worse than on it, and beyond 60 degrees it is not trusted
# (it misses more than 5 % of the balls there); balls under 2.5 px are not found reliably.
imaging:
  noise_model:
    radius_px:
      - 2.603096117882159
      - 3.5481179500846385
      - 4.875892549208487
      - 6.940189370619665
      - 9.817107853310606
      - 13.997832820855463
      - 19.613946178594095
      - 27.651281392771295
      - 36.86058803647541
    sigma_center_px:
      - 0.032560843662643724
      - 0.015835596239168945
      - 0.008020240318437762
      - 0.007077105395280926
      - 0.0052343279113253455
      - 0.004790507991589335
      - 0.004213553009569175
      - 0.004452412032084576
      - 0.008170202920986362
    sigma_radius_px:
      - 0.025837087815908977
      - 0.014144182308616507
      - 0.006800086961375245
      - 0.005080423611886017
      - 0.004348057377213299
      - 0.0030919826344142794
      - 0.003594112131186701
      - 0.0035238569271558505
      - 0.007434017009441755
    bias_radius_px:
      - -0.0019289846070058212
      - 8.025524630337122e-05
      - -0.00019008062204222382
      - -4.712309917335346e-05
      - -0.00036412748972084185
      - 0.00015952266147234494
      - -7.342682033969625e-05
      - -0.001407839145335047
      - -0.00504465354545633
    min_radius_px: 2.5
    border_margin_px: 1.5
    reference_noise_dn: 2.0
    reference_contrast_dn: 67.46629585174124
    brightness_sigma_center_px: 0.037
    brightness_sigma_radius_px: 0.129
    detection_share:
      - 1.0
    detection_probability:
      - 0.9989412387506618
    off_axis_deg:
      - 45.0
      - 50.0
      - 55.0
      - 60.0
    off_axis_factor:
      - 1.0
      - 1.556654567878963
      - 2.2291173055634395
      - 3.2473077006772875
    max_off_axis_deg: 60.0
