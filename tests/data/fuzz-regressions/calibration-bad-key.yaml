%YAML:1.0
---
image_width: 752
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   :dt d
   data: [ 1002.5, 0., 377.1, 0., 1001.9, 241.3, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.21, 0.08, 0.0004, -0.0002, -0.01 ]
