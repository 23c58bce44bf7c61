# The paper's lab with the paper's camera as the only entry of its catalogue
# (paper-camera-catalogue.yaml): `throwcam network studies/paper/network.yaml --hardware
# ids-ui-1220re-m-gl+lens-6mm ids-ui-1220re-m-gl+lens-6mm ids-ui-1220re-m-gl+lens-6mm` places
# three of them exactly as `throwcam plan studies/paper/scene.yaml --cameras 3` does
# (tests/workflows/network_test.cc), and prices them. The scene as studies/paper/scene.yaml.
name: paper-network
seed: 42

object:                      # the thrown sphere
  radius_m: 0.0322
  mass_kg: 0.056
  drag_coefficient: 0.35
  lift_coefficient: 0.0      # Magnus lift; 0 = spin has no effect
  color_rgb: [206, 222, 60]  # tennis-ball yellow

environment:
  gravity_m_s2: 9.81
  air_density_kg_m3: 1.204

launch:
  position_m: [0.0, 0.0, 0.0]
  speed_m_s: 11.0
  azimuth_deg: 0.0           # heading in the X-Y plane from +Y toward +X
  inclination_deg: 8.0       # above the X-Y plane
  spin_rad_s: [0.0, 0.0, 0.0]
  jitter:                    # each throw draws uniformly within ± these
    speed_m_s: 0.001
    azimuth_deg: 0.001
    inclination_deg: 0.001
  throws: 50

capture:
  fps: 60
  frames: 17                 # at most; frame k is taken at t = k / fps
  catch_plane_y_m: 2.9       # the flight ends where the ball crosses this plane

sensor:                      # shared by all cameras unless a camera names its own
  resolution_px: [752, 480]
  pixel_pitch_m: 6.0e-6
  focal_length_m: 6.0e-3
  noise_sigma_dn: 2.0        # Gaussian sensor noise, in 8-bit grey levels

cameras:                     # Table 3 of the paper, each aimed at the launch point
  - name: C1
    position_m: [-0.2, -0.5, 0.1]
    look_at_m: [0.0, 0.0, 0.0]
  - name: C2
    position_m: [-0.4, -0.6, 0.2]
    look_at_m: [0.0, 0.0, 0.0]
  - name: C3
    position_m: [0.2, 2.9, 0.2]
    look_at_m: [0.0, 0.0, 0.0]
  - name: C4
    position_m: [0.1, 3.0, 0.4]
    look_at_m: [0.0, 0.0, 0.0]

# The lab as a 3-D plant, shared by the paper's studies.
plant_file: lab.yaml

# The real rig: how far the true rig may lie from this file's (throwcam params, rig.*). The
# paper's cameras are IDS UI-1220RE-M-GL (IDS's datasheet: global shutter, USB 2.0, an
# opto-isolated trigger input), triggered together; calibration and ball as throwcam's defaults
# (a good board calibration; the ITF's tennis ball). `rig: ideal` is the exact rig.
rig:
  time:
    trigger: hardware          # one trigger for all cameras: 1 us
    readout_s: 0               # global shutter

network:
  catalogue: paper-camera-catalogue.yaml
