# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.04655227321065083, -0.1745544706104034, 0.03241906465416908]
    yaw_deg: -20.275789674685594
    pitch_deg: -7.350206793227378
    roll_deg: 0.0
  - name: P2
    position_m: [1.3429645923374245, 3.389475202745576, -0.4750633638541167]
    yaw_deg: -132.00128299482193
    pitch_deg: 22.49720259912279
    roll_deg: 0.0
  - name: P3
    position_m: [0.6099854797890651, 0.06201688564745193, -0.33464020566092734]
    yaw_deg: -31.661150884595468
    pitch_deg: 19.920660147248334
    roll_deg: 0.0
