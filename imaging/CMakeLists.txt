throwcam_add_library(imaging
  SOURCES sensor.cc camera_pose.cc camera.cc sphere_projection.cc sphere_model.cc rig.cc
          error_budget.cc
          plant_view.cc pixel_coverage.cc polygon_coverage.cc foreground.cc part_image.cc part_pose.cc binary_median.cc blobs.cc renderer.cc detector.cc reconstruction.cc
          error_model.cc
          image_pipeline.cc trajectory_errors.cc
  DEPS throwcam::core throwcam::world opencv_core opencv_imgproc)
