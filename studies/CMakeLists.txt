# Study files and what reads them: the loader and its archives, calibration files, background
# images, the CSV tables throwcam writes and reads back (datasets, observed tracks).
throwcam_add_library(studies
  SOURCES study.cc yaml_archive.cc study_loader.cc text_file.cc calibration_file.cc
          backgrounds.cc image_header.cc plant_loader.cc study_work.cc plan_file.cc csv_table.cc dataset_file.cc observed_track_file.cc
          detections_file.cc
  DEPS throwcam::dynamics throwcam::imaging throwcam::planner throwcam::prediction throwcam::world yaml-cpp
       opencv_imgcodecs)
