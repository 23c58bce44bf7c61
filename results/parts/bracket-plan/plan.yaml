# Cameras chosen by throwcam plan for the part; paste into a study.
cameras:
  - name: P1
    position_m: [0.7317917127141154, 2.376362193090961, -0.30224255404855227]
    yaw_deg: -162.8839830153035
    pitch_deg: 6.93053415880849
    roll_deg: 0.0
  - name: P2
    position_m: [0.04656785557658944, -0.18046234932294497, -0.010503469531883552]
    yaw_deg: -14.469379271745801
    pitch_deg: 3.2256051124117318
    roll_deg: 0.0
  - name: P3
    position_m: [-0.2557241611485828, -0.4996535147990593, -0.16512759800124113]
    yaw_deg: 27.103502173265944
    pitch_deg: 16.393465096163087
    roll_deg: 0.0
