# The network chosen by throwcam network: paste 'cameras' into a study and
# 'rig_cameras' into its rig section as 'cameras'.
cameras:
  - name: N1
    position_m: [-2.1510130373023193, -1.0810262620330482, 0.8344553313351499]
    yaw_deg: 45.48588483257237
    pitch_deg: -18.05067701780387
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
  - name: N2
    position_m: [-2.027175133638082, 1.9253054014674642, 0.575467282630933]
    yaw_deg: 102.59549610537998
    pitch_deg: -3.503821652911457
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
  - name: N3
    position_m: [-1.9614296065064984, 4.2977370794617435, 0.6497703422396311]
    yaw_deg: 124.04315914501197
    pitch_deg: -1.6580003478511802
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
  - name: N4
    position_m: [0.006875000000000006, -1.2, 0.33497606506633076]
    yaw_deg: 19.44471068958296
    pitch_deg: -5.413547133620346
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.006
      noise_sigma_dn: 2.0
  - name: N5
    position_m: [2.2, 4.252643403502735, 1.4842354057241813]
    yaw_deg: -143.07587079430334
    pitch_deg: -29.896880455000666
    roll_deg: 0.0
    sensor:
      resolution_px: [1456, 1088]
      pixel_pitch_m: 3.45e-06
      focal_length_m: 0.005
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
