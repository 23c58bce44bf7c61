throwcam_add_library(imaging
  SOURCES sensor.cc camera_pose.cc camera.cc sphere_projection.cc
  DEPS throwcam::core)
