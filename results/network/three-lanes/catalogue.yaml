# The hardware catalogue as throwcam network priced it.
currency: EUR
price_date: 2026-12
per_camera_cost: 60.0
bodies:
  - name: ids-ui-1220re-m-gl
    model: IDS uEye UI-1220RE-M-GL
    sensor_chip: onsemi MT9V032 (1/3", global shutter)
    resolution_px: [752, 480]
    pixel_pitch_m: 6e-06
    max_fps: 87.2
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: usb2
    mount: c
    saturation_e: 0.0
    read_noise_e: 0.0
    price: 350.0
    source: IDS UI-1220RE-M-GL data sheet (the paper's camera)
  - name: basler-a2a1920-160umbas
    model: Basler ace 2 a2A1920-160umBAS
    sensor_chip: Sony IMX392 (1/2.3", global shutter)
    resolution_px: [1920, 1200]
    pixel_pitch_m: 3.45e-06
    max_fps: 160.0
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: usb3
    mount: c
    saturation_e: 10500.0
    read_noise_e: 2.4
    price: 560.0
    source: Basler a2A1920-160umBAS data sheet and EMVA 1288 report
  - name: basler-a2a1920-51gmbas
    model: Basler ace 2 a2A1920-51gmBAS
    sensor_chip: Sony IMX392 (1/2.3", global shutter)
    resolution_px: [1920, 1200]
    pixel_pitch_m: 3.45e-06
    max_fps: 51.0
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: gige
    mount: c
    saturation_e: 10500.0
    read_noise_e: 2.4
    price: 470.0
    source: Basler a2A1920-51gmBAS data sheet
  - name: basler-aca720-520um
    model: Basler ace acA720-520um
    sensor_chip: Sony IMX287 (1/2.9", global shutter)
    resolution_px: [720, 540]
    pixel_pitch_m: 6.9e-06
    max_fps: 525.0
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: usb3
    mount: c
    saturation_e: 22000.0
    read_noise_e: 2.5
    price: 430.0
    source: Basler acA720-520um data sheet and EMVA 1288 report
  - name: flir-bfs-u3-16s2m
    model: Teledyne FLIR Blackfly S BFS-U3-16S2M-CS
    sensor_chip: Sony IMX273 (1/2.9", global shutter)
    resolution_px: [1440, 1080]
    pixel_pitch_m: 3.45e-06
    max_fps: 226.0
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: usb3
    mount: c
    saturation_e: 11000.0
    read_noise_e: 2.3
    price: 460.0
    source: FLIR Blackfly S BFS-U3-16S2M data sheet and EMVA 1288 imaging performance
  - name: flir-bfs-u3-04s2m
    model: Teledyne FLIR Blackfly S BFS-U3-04S2M-CS
    sensor_chip: Sony IMX287 (1/2.9", global shutter)
    resolution_px: [720, 540]
    pixel_pitch_m: 6.9e-06
    max_fps: 522.0
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: usb3
    mount: c
    saturation_e: 22000.0
    read_noise_e: 2.5
    price: 420.0
    source: FLIR Blackfly S BFS-U3-04S2M data sheet and EMVA 1288 imaging performance
  - name: alvium-1800-u-158m
    model: Allied Vision Alvium 1800 U-158m
    sensor_chip: Sony IMX273 (1/2.9", global shutter)
    resolution_px: [1456, 1088]
    pixel_pitch_m: 3.45e-06
    max_fps: 249.0
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: usb3
    mount: c
    saturation_e: 11000.0
    read_noise_e: 2.3
    price: 330.0
    source: Allied Vision Alvium 1800 U-158m data sheet
  - name: alvium-1800-u-040m
    model: Allied Vision Alvium 1800 U-040m
    sensor_chip: Sony IMX287 (1/2.9", global shutter)
    resolution_px: [728, 544]
    pixel_pitch_m: 6.9e-06
    max_fps: 495.0
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: usb3
    mount: c
    saturation_e: 22000.0
    read_noise_e: 2.5
    price: 310.0
    source: Allied Vision Alvium 1800 U-040m data sheet
  - name: rpi-gs-camera
    model: Raspberry Pi Global Shutter Camera
    sensor_chip: Sony IMX296LQR (1/2.9", global shutter)
    resolution_px: [1456, 1088]
    pixel_pitch_m: 3.45e-06
    max_fps: 60.38
    shutter: global
    readout_s: 0.0
    trigger_input: true
    interface: csi2
    mount: cs
    saturation_e: 0.0
    read_noise_e: 0.0
    price: 50.0
    source: Raspberry Pi Global Shutter Camera product brief
  - name: rpi-hq-camera
    model: Raspberry Pi High Quality Camera (2x2 binned 1332x990 mode)
    sensor_chip: Sony IMX477 (1/2.3", rolling shutter)
    resolution_px: [1332, 990]
    pixel_pitch_m: 3.1e-06
    max_fps: 120.0
    shutter: rolling
    readout_s: 0.008
    trigger_input: false
    interface: csi2
    mount: cs
    saturation_e: 0.0
    read_noise_e: 0.0
    price: 50.0
    source: Raspberry Pi High Quality Camera product brief; libcamera's IMX477 sensor modes
lenses:
  - name: kowa-lm6hc
    model: Kowa LM6HC 6 mm f/1.8
    focal_length_m: 0.006
    mount: c
    image_circle_m: 0.016
    distortion: low
    price: 290.0
    source: Kowa LM6HC data sheet (1" format)
  - name: kowa-lm8hc
    model: Kowa LM8HC 8.5 mm f/1.3
    focal_length_m: 0.0085
    mount: c
    image_circle_m: 0.016
    distortion: low
    price: 260.0
    source: Kowa LM8HC data sheet (1" format)
  - name: kowa-lm12hc
    model: Kowa LM12HC 12.5 mm f/1.4
    focal_length_m: 0.0125
    mount: c
    image_circle_m: 0.016
    distortion: low
    price: 260.0
    source: Kowa LM12HC data sheet (1" format)
  - name: computar-h0514-mp2
    model: Computar H0514-MP2 5 mm f/1.4
    focal_length_m: 0.005
    mount: c
    image_circle_m: 0.011
    distortion: high
    price: 150.0
    source: Computar H0514-MP2 data sheet (2/3" format)
  - name: computar-m0814-mp2
    model: Computar M0814-MP2 8 mm f/1.4
    focal_length_m: 0.008
    mount: c
    image_circle_m: 0.011
    distortion: medium
    price: 150.0
    source: Computar M0814-MP2 data sheet (2/3" format)
  - name: computar-m1214-mp2
    model: Computar M1214-MP2 12 mm f/1.4
    focal_length_m: 0.012
    mount: c
    image_circle_m: 0.011
    distortion: low
    price: 140.0
    source: Computar M1214-MP2 data sheet (2/3" format)
  - name: fujinon-hf6xa-5m
    model: Fujinon HF6XA-5M 6 mm f/1.9
    focal_length_m: 0.006
    mount: c
    image_circle_m: 0.011
    distortion: low
    price: 280.0
    source: Fujifilm Fujinon HF-XA-5M series data sheet (2/3" format)
  - name: rpi-6mm-cs
    model: Raspberry Pi 6 mm wide-angle lens (CS)
    focal_length_m: 0.006
    mount: cs
    image_circle_m: 0.008
    distortion: high
    price: 25.0
    source: Raspberry Pi lens product brief (1/2" format)
  - name: rpi-16mm-c
    model: Raspberry Pi 16 mm telephoto lens (C)
    focal_length_m: 0.016
    mount: c
    image_circle_m: 0.016
    distortion: medium
    price: 50.0
    source: Raspberry Pi lens product brief (1" format)
interfaces:
  - name: usb2
    host: USB 2.0 host controller (PCIe card)
    bandwidth_gbit_s: 0.32
    max_cameras: 1
    price: 25.0
    source: USB 2.0 specification; IDS uEye camera manual (bandwidth per controller)
  - name: usb3
    host: USB 3.0 host controller (one port of a card with a controller per port)
    bandwidth_gbit_s: 3.2
    max_cameras: 2
    price: 60.0
    source: Basler and FLIR USB3 Vision application notes (two cameras at full rate per controller)
  - name: gige
    host: Gigabit Ethernet port (PoE NIC)
    bandwidth_gbit_s: 0.95
    max_cameras: 1
    price: 50.0
    source: GigE Vision; 1 Gbit/s per port
  - name: csi2
    host: Raspberry Pi 5 (two camera connectors), power supply and card
    bandwidth_gbit_s: 6.0
    max_cameras: 2
    price: 90.0
    source: Raspberry Pi 5 product brief
