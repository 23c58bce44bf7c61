# Cameras chosen by throwcam plan for the part; paste into a study.
cameras:
  - name: P1
    position_m: [0.4145112259528291, 2.1347033647059357, 0.5086277641921444]
    yaw_deg: -169.01120100150146
    pitch_deg: -13.164674409052887
    roll_deg: 0.0
  - name: P2
    position_m: [0.0821424505943325, -0.20829305283388855, 0.02011361230161214]
    yaw_deg: -21.522293367289343
    pitch_deg: -5.133163412830972
    roll_deg: 0.0
  - name: P3
    position_m: [-0.2571260213809957, -0.49975082562537854, 0.10046471464966474]
    yaw_deg: 27.226202988288392
    pitch_deg: -10.134974431125535
    roll_deg: 0.0
