# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [-0.20007579092966649, 3.1229315721250996, 0.03502579158301326]
    yaw_deg: 157.1377199947925
    pitch_deg: 11.106150598273635
    roll_deg: 0.0
  - name: P2
    position_m: [1.2209635290239178, 2.8486213790055865, 1.0320994736109663]
    yaw_deg: -136.54108678017718
    pitch_deg: -31.935949304238754
    roll_deg: 0.0
  - name: P3
    position_m: [-1.2840624676666665, 1.2231936644852737, 0.15326952797987592]
    yaw_deg: 114.80148690917301
    pitch_deg: 6.723137918813268
    roll_deg: 0.0
