cam0:
  cam_overlaps: [1]
  camera_model: pinhole
  distortion_coeffs: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]
  distortion_model: radtan
  intrinsics: [458.654, 457.296, 367.215, 248.375]
  resolution: [752, 480]
  rostopic: /cam0/image_raw
cam1:
  T_cn_cnm1:
  - [0.9999025240692587, -0.0019985044733296, -0.0138181669929338, -0.1100738623090093]
  - [0.0021907003023893, 0.9999025240692587, 0.0139055866870946, 0.0003991202505493]
  - [0.0137890226830006, -0.0139344862003224, 0.9998078294049876, -0.0008537671010616]
  - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: [0]
  camera_model: pinhole
  distortion_coeffs: [-0.0134, 0.0021, -0.0007, 0.0001]
  distortion_model: equidistant
  intrinsics: [457.587, 456.134, 379.999, 255.238]
  resolution: [752, 480]
  rostopic: /cam1/image_raw
