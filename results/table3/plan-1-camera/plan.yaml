# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.09836058556664747, -0.2533217232984545, 0.033063519377435194]
    yaw_deg: -21.220358004853132
    pitch_deg: -6.937080738849842
    roll_deg: 0.0
