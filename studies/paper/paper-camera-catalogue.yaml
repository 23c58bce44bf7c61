# The paper's camera alone, as a catalogue: an IDS UI-1220RE-M-GL with a 6 mm lens (the
# paper's Section 4). `throwcam network studies/paper/network.yaml` with it places the same
# cameras as `throwcam plan` does for the same number (its test: tests/workflows/network_test.cc).
currency: EUR
price_date: "2026-12"
per_camera_cost: 60
bodies:
  - name: ids-ui-1220re-m-gl
    model: IDS uEye UI-1220RE-M-GL
    sensor_chip: onsemi MT9V032 (1/3", global shutter)
    resolution_px: [752, 480]
    pixel_pitch_m: 6.0e-6
    max_fps: 87.2
    shutter: global
    trigger_input: true
    interface: usb2
    mount: c
    price: 350
    source: IDS UI-1220RE-M-GL data sheet (the paper's camera)
lenses:
  - name: lens-6mm
    model: 6 mm C-mount lens (the paper's)
    focal_length_m: 6.0e-3
    mount: c
    image_circle_m: 8.0e-3
    distortion: medium   # the rig's own k1 sigma: the study's tolerance as it stands
    price: 120
    source: the paper, Section 4
interfaces:
  - name: usb2
    host: USB 2.0 host controller (PCIe card)
    bandwidth_gbit_s: 0.32
    max_cameras: 1
    price: 25
    source: USB 2.0 specification
