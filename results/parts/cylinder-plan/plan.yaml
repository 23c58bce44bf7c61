# Cameras chosen by throwcam plan for the part; paste into a study.
cameras:
  - name: P1
    position_m: [0.06481077680031255, -0.21580850843035476, -0.028030575445082737]
    yaw_deg: -16.71586031796583
    pitch_deg: 7.091036249610573
    roll_deg: 0.0
  - name: P2
    position_m: [0.19700436610062494, -0.4996870319557929, 0.0689388491098345]
    yaw_deg: -21.517111611320125
    pitch_deg: -7.3138734799436715
    roll_deg: 0.0
  - name: P3
    position_m: [1.2939289777442027, 2.3549644689771814, 0.9669055714655379]
    yaw_deg: -151.2135226660517
    pitch_deg: -19.790874801317628
    roll_deg: 0.0
