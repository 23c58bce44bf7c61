# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.05712890625, -0.17130678010912034, 0.021591892933825074]
    yaw_deg: -18.442969403878823
    pitch_deg: -6.818405753233708
    roll_deg: 0.0
