# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.048840084815635273, -0.17412374494274435, 0.0258919231063391]
    yaw_deg: -20.320396415928254
    pitch_deg: -7.191369051402704
    roll_deg: 0.0
  - name: P2
    position_m: [1.4206607133425968, 0.074827325959648, -0.17685724502112476]
    yaw_deg: -46.60067934953626
    pitch_deg: -1.9165800083803457
    roll_deg: 0.0
  - name: P3
    position_m: [0.5990490289611596, 3.3153261337947715, -0.4046077551929144]
    yaw_deg: -148.4346673941488
    pitch_deg: 22.28899682890434
    roll_deg: 0.0
