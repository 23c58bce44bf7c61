# The network chosen by throwcam network: paste 'cameras' into a study and
# 'rig_cameras' into its rig section as 'cameras'.
cameras:
  - name: N1
    position_m: [-2.0229687500000004, -1.2, 0.02950212777951894]
    yaw_deg: 39.64087931938176
    pitch_deg: 14.393688005440152
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
  - name: N2
    position_m: [-2.0744108248755455, 1.8261814651707693, 0.5449204076309331]
    yaw_deg: 98.5137172295743
    pitch_deg: -8.62678291228777
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
  - name: N3
    position_m: [-1.9597521584272468, 4.2977370794617435, 0.6497703422396311]
    yaw_deg: 124.05847348964458
    pitch_deg: -4.660027724701808
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
  - name: N4
    position_m: [0.0, -1.2, -0.017849715497122536]
    yaw_deg: 18.549187918422383
    pitch_deg: 2.0766311040403895
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
  - name: N5
    position_m: [1.3922002629677637, -1.2, 0.7101801640013086]
    yaw_deg: -15.910552104988351
    pitch_deg: -15.406537365921963
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
rig_cameras:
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
