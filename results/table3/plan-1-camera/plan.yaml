# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.06650390625, -0.1780806147843066, -0.04062426783154252]
    yaw_deg: -20.478061578388605
    pitch_deg: 12.063048872337303
    roll_deg: 0.0
