# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [-0.016937255859375014, -0.20753120730390345, 0.004346972803890013]
    yaw_deg: 4.665742923162789
    pitch_deg: -1.195973359998226
    roll_deg: 0.0
