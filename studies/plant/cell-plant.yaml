# The throwing cell of studies/plant/cell.yaml as a 3-D plant, in world coordinates (+Z up, metres):
# the floor 1 m below the launch point, the hall, racks, the conveyor, windows, crates of the
# ball's own hue. Shared by the plant studies (plant_file: cell-plant.yaml).
floor:
  z_m: -1.0
  color_rgb: [118, 120, 124]
  texture: {pattern: checker, scale_m: 1.0, color2_rgb: [108, 110, 114]}
walls:
  distance_m: 7.0
  height_m: 6.0
  color_rgb: [160, 162, 158]
boxes:
  # racking along the aisle: hides part of the flight from the +x side
  - {name: rack-1, center_m: [2.4, 1.0, 0.0], size_m: [0.6, 1.8, 2.0], color_rgb: [200, 90, 40],
     texture: {pattern: stripes, scale_m: 0.45, color2_rgb: [70, 75, 85]}}
  - {name: rack-2, center_m: [2.4, 3.2, 0.0], size_m: [0.6, 1.8, 2.0], color_rgb: [200, 90, 40],
     texture: {pattern: stripes, scale_m: 0.45, color2_rgb: [70, 75, 85]}}
  - {name: rack-3, center_m: [-2.6, 2.0, 0.2], size_m: [0.6, 3.0, 2.4], yaw_deg: 0, color_rgb: [60, 90, 150],
     texture: {pattern: stripes, scale_m: 0.6, color2_rgb: [180, 180, 176]}}
  # the conveyor beside the flight, its belt striped
  - {name: conveyor, center_m: [-1.3, 1.8, -0.62], size_m: [0.5, 5.0, 0.76], color_rgb: [50, 52, 58],
     texture: {pattern: stripes, scale_m: 0.2, color2_rgb: [90, 92, 98]}}
  # crates of the ball's own hue, and cardboard
  - {name: crate-yellow-1, center_m: [-1.3, 1.2, -0.09], size_m: [0.4, 0.4, 0.3], yaw_deg: 8, color_rgb: [204, 218, 64]}
  - {name: crate-yellow-2, center_m: [1.6, 2.5, -0.75], size_m: [0.5, 0.5, 0.5], yaw_deg: -12, color_rgb: [198, 214, 58]}
  - {name: crate-yellow-3, center_m: [0.9, 5.4, -0.55], size_m: [0.6, 0.6, 0.9], color_rgb: [210, 224, 66]}
  - {name: cardboard-1, center_m: [-1.3, 2.6, -0.1], size_m: [0.45, 0.35, 0.3], yaw_deg: 20, color_rgb: [176, 132, 84]}
  - {name: cardboard-2, center_m: [1.5, -1.2, -0.65], size_m: [0.6, 0.5, 0.7], color_rgb: [160, 120, 76]}
  # the far wall's windows, bright daylight
  - {name: window-1, center_m: [-2.5, 6.95, 1.6], size_m: [2.0, 0.05, 1.6], color_rgb: [232, 238, 244]}
  - {name: window-2, center_m: [0.5, 6.95, 1.6], size_m: [2.0, 0.05, 1.6], color_rgb: [232, 238, 244]}
  - {name: window-3, center_m: [3.5, 6.95, 1.6], size_m: [2.0, 0.05, 1.6], color_rgb: [232, 238, 244]}
cylinders:
  - {name: pillar, base_m: [-2.2, -2.5, -1.0], radius_m: 0.25, height_m: 7.0, color_rgb: [150, 150, 150]}
  - {name: catcher-arm, base_m: [0.0, 4.3, 0.3], radius_m: 0.12, height_m: 0.5, color_rgb: [230, 120, 30]}
