# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [-0.04535240364795464, -0.2047823719455063, 0.0037410579373249484]
    yaw_deg: 6.7923312751850355
    pitch_deg: -1.025673611986909
    roll_deg: 0.0
  - name: P2
    position_m: [-0.1746400175272393, 3.130372094256333, -0.032928573703793595]
    yaw_deg: 158.15894179521825
    pitch_deg: 13.025528660842086
    roll_deg: 0.0
  - name: P3
    position_m: [-0.6165785963582412, 0.41160054564910825, -0.2816235289275999]
    yaw_deg: 33.45479194073439
    pitch_deg: 20.153266116452073
    roll_deg: 0.0
