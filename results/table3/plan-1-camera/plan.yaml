# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.0890625, -0.23998839839252445, 0.013629432426047498]
    yaw_deg: -20.360478690906792
    pitch_deg: -3.0477674523163545
    roll_deg: 0.0
