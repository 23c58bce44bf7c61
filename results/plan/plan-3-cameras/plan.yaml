# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.10530233903577571, -0.19537432199670807, 0.055608913353840106]
    yaw_deg: -21.305359528744575
    pitch_deg: -9.282150783747502
    roll_deg: 0.0
  - name: P2
    position_m: [-0.9460435585425702, 0.3922263446603705, 1.213538311399793]
    yaw_deg: 60.91575663776634
    pitch_deg: -49.61609475530967
    roll_deg: 0.0
  - name: P3
    position_m: [1.2769237079421085, 1.6721939958467185, 0.03366270480472906]
    yaw_deg: -65.92631251039916
    pitch_deg: 12.69930282128946
    roll_deg: 0.0
