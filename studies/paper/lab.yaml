# The paper's lab as a 3-D plant (Qadeer et al., Figs. 8, 9, 11): the mechanical launcher on
# its stand at the origin, the catching side 3 m ahead, tables along the side walls with boxes
# on them (one of the ball's own hue), shelving behind the launcher, a whiteboard. The floor is
# 1 m below the launch point. Shared by every study in studies/paper/ (plant_file: lab.yaml).
floor:
  z_m: -1.0
  color_rgb: [128, 128, 132]
  texture: {pattern: checker, scale_m: 0.5, color2_rgb: [116, 117, 122]}
walls:
  distance_m: 5.0
  height_m: 3.5
  color_rgb: [172, 170, 162]
boxes:
  - {name: launcher-stand, center_m: [0.0, -0.2, -0.55], size_m: [0.4, 0.6, 0.9], color_rgb: [70, 80, 95]}
  - {name: launcher, center_m: [0.0, -0.25, -0.07], size_m: [0.12, 0.4, 0.06], color_rgb: [40, 44, 52]}
  - {name: table-left, center_m: [-2.3, 1.5, -0.625], size_m: [0.8, 3.0, 0.75], color_rgb: [150, 112, 72]}
  - {name: table-right, center_m: [2.3, 1.5, -0.625], size_m: [0.8, 3.0, 0.75], color_rgb: [150, 112, 72]}
  - {name: box-1, center_m: [-2.4, 0.6, -0.1], size_m: [0.4, 0.3, 0.3], yaw_deg: 10, color_rgb: [176, 132, 84]}
  - {name: box-2, center_m: [-2.2, 2.3, -0.05], size_m: [0.35, 0.45, 0.4], yaw_deg: -20, color_rgb: [160, 118, 74]}
  - {name: crate-yellow, center_m: [2.35, 1.1, -0.1], size_m: [0.4, 0.4, 0.3], yaw_deg: 15, color_rgb: [200, 214, 62]}
  - {name: box-3, center_m: [2.2, 2.6, -0.08], size_m: [0.45, 0.35, 0.35], color_rgb: [60, 92, 160]}
  - {name: shelving, center_m: [0.0, -3.0, 0.0], size_m: [3.0, 0.5, 2.0], color_rgb: [190, 96, 40],
     texture: {pattern: stripes, scale_m: 0.4, color2_rgb: [90, 90, 96]}}
  - {name: whiteboard, center_m: [4.95, 1.0, 0.4], size_m: [0.05, 2.4, 1.2], color_rgb: [236, 238, 240]}
  - {name: cabinet, center_m: [-4.6, -1.5, 0.0], size_m: [0.6, 1.2, 2.0], color_rgb: [120, 128, 136]}
cylinders:
  - {name: catcher-base, base_m: [0.0, 3.6, -1.0], radius_m: 0.2, height_m: 0.75, color_rgb: [230, 120, 30]}
