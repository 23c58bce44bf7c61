# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.04224939567336641, -0.15109341192213174, 0.016608643889905437]
    yaw_deg: -20.237108410680765
    pitch_deg: -5.984127277417458
    roll_deg: 0.0
  - name: P2
    position_m: [-1.4376860825874205, 0.6134130855356105, 1.3610453370900935]
    yaw_deg: 54.07945030644763
    pitch_deg: -40.13494288315926
    roll_deg: 0.0
  - name: P3
    position_m: [1.0341874500213348, -0.37913908051036016, -0.33153476314833635]
    yaw_deg: -37.50296736734882
    pitch_deg: 5.614925394271623
    roll_deg: 0.0
