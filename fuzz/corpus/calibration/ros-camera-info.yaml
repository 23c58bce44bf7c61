image_width: 800
image_height: 600
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [ 6.3544e+02, 0., 4.0312e+02, 0., 6.3691e+02, 2.9634e+02, 0., 0., 1. ]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [ -0.3412, 0.1221, 0.0012, -0.0007, -0.0201 ]
rectification_matrix:
  rows: 3
  cols: 3
  data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
projection_matrix:
  rows: 3
  cols: 4
  data: [ 5.6e+02, 0., 4.0e+02, 0., 0., 5.9e+02, 2.9e+02, 0., 0., 0., 1., 0. ]
