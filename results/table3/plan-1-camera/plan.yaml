# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [-0.06668188960814164, -0.18618454388613742, -0.051021453625793356]
    yaw_deg: 19.70495645997788
    pitch_deg: 14.466278814751764
    roll_deg: 0.0
