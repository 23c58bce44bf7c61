# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [-0.10703677646609264, -0.2744094669173526, 0.04654613387439012]
    yaw_deg: 21.308879775994736
    pitch_deg: -8.979999645907737
    roll_deg: 0.0
