# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.05532648189879094, -0.21320587479781433, -0.029655867877743443]
    yaw_deg: -19.67311028513794
    pitch_deg: 7.915018398713062
    roll_deg: 0.0
  - name: P2
    position_m: [-1.2057910074771603, 0.053425919768812384, -0.43895764790423947]
    yaw_deg: 42.17009559502828
    pitch_deg: 14.708683728757162
    roll_deg: 0.0
  - name: P3
    position_m: [-0.902022508201455, 3.361167535826972, -0.08520501575880353]
    yaw_deg: 136.4918024787137
    pitch_deg: 9.346568643330787
    roll_deg: 0.0
