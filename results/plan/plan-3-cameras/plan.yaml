# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [-0.20274378706513638, 3.1205558347449998, 0.03490975259760519]
    yaw_deg: 157.08737917132697
    pitch_deg: 11.120710097405759
    roll_deg: 0.0
  - name: P2
    position_m: [-1.168553896335371, 2.921656750215881, 1.3661735786781344]
    yaw_deg: 137.18937057026687
    pitch_deg: -37.39683621210478
    roll_deg: 0.0
  - name: P3
    position_m: [1.3844427802240145, 1.8016472308602425, 0.2673249487849827]
    yaw_deg: -123.28214581545272
    pitch_deg: -17.885947418171543
    roll_deg: 0.0
