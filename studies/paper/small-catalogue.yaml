# Three bodies and two lenses of data/hardware/catalogue.yaml (its figures and sources): the
# catalogue the network search is checked against an exhaustive search on
# (studies/paper/network-small.yaml).
currency: EUR
price_date: 2026-12
per_camera_cost: 60
bodies:
- name: ids-ui-1220re-m-gl
  model: IDS uEye UI-1220RE-M-GL
  sensor_chip: onsemi MT9V032 (1/3", global shutter)
  resolution_px:
  - 752
  - 480
  pixel_pitch_m: 6.0e-06
  max_fps: 87.2
  shutter: global
  trigger_input: true
  interface: usb2
  mount: c
  price: 350
  source: IDS UI-1220RE-M-GL data sheet (the paper's camera)
- name: alvium-1800-u-158m
  model: Allied Vision Alvium 1800 U-158m
  sensor_chip: Sony IMX273 (1/2.9", global shutter)
  resolution_px:
  - 1456
  - 1088
  pixel_pitch_m: 3.45e-06
  max_fps: 249
  shutter: global
  trigger_input: true
  interface: usb3
  mount: c
  saturation_e: 11000
  read_noise_e: 2.3
  price: 330
  source: Allied Vision Alvium 1800 U-158m data sheet
- name: rpi-gs-camera
  model: Raspberry Pi Global Shutter Camera
  sensor_chip: Sony IMX296LQR (1/2.9", global shutter)
  resolution_px:
  - 1456
  - 1088
  pixel_pitch_m: 3.45e-06
  max_fps: 60.38
  shutter: global
  trigger_input: true
  interface: csi2
  mount: cs
  price: 50
  source: Raspberry Pi Global Shutter Camera product brief
lenses:
- name: kowa-lm6hc
  model: Kowa LM6HC 6 mm f/1.8
  focal_length_m: 0.006
  mount: c
  image_circle_m: 0.016
  distortion: low
  price: 290
  source: Kowa LM6HC data sheet (1" format)
- name: computar-m0814-mp2
  model: Computar M0814-MP2 8 mm f/1.4
  focal_length_m: 0.008
  mount: c
  image_circle_m: 0.011
  distortion: medium
  price: 150
  source: Computar M0814-MP2 data sheet (2/3" format)
interfaces:
- name: usb2
  host: USB 2.0 host controller (PCIe card)
  bandwidth_gbit_s: 0.32
  max_cameras: 1
  price: 25
  source: USB 2.0 specification; IDS uEye camera manual (bandwidth per controller)
- name: usb3
  host: USB 3.0 host controller (one port of a card with a controller per port)
  bandwidth_gbit_s: 3.2
  max_cameras: 2
  price: 60
  source: Basler and FLIR USB3 Vision application notes (two cameras at full rate per controller)
- name: csi2
  host: Raspberry Pi 5 (two camera connectors), power supply and card
  bandwidth_gbit_s: 6.0
  max_cameras: 2
  price: 90
  source: Raspberry Pi 5 product brief
