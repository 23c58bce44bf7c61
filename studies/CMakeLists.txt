# Study files and what reads them: the loader and its archives, calibration files, background
# images, the CSV tables throwcam writes and reads back (datasets, observed tracks).
throwcam_add_library(studies
  SOURCES study.cc yaml_archive.cc study_loader.cc text_file.cc calibration_file.cc
          backgrounds.cc image_header.cc plant_loader.cc study_work.cc plan_file.cc csv_table.cc dataset_file.cc observed_track_file.cc
          detections_file.cc image_codecs.cc private_files.cc recorded_flights.cc
  DEPS throwcam::dynamics throwcam::imaging throwcam::planner throwcam::prediction throwcam::world yaml-cpp
       ${CMAKE_DL_LIBS})
# The installed lib/throwcam/ (studies/private_files.h).
target_compile_definitions(throwcam_studies PRIVATE
  THROWCAM_INSTALL_PRIVATE_DIR="${CMAKE_INSTALL_PREFIX}/lib/throwcam")

# OpenCV's imgcodecs in a module of its own, opened on the first image read or written
# (studies/image_codecs.h): a command that reads no image does not load its 120 libraries.
add_library(throwcam_image_codecs MODULE image_codecs_module.cc)
target_compile_options(throwcam_image_codecs PRIVATE ${THROWCAM_WARNINGS})
target_link_libraries(throwcam_image_codecs PRIVATE opencv_core opencv_imgcodecs)
set_target_properties(throwcam_image_codecs PROPERTIES PREFIX "lib"
  LIBRARY_OUTPUT_DIRECTORY "${THROWCAM_PRIVATE_BUILD_DIR}" CXX_VISIBILITY_PRESET hidden)
add_dependencies(throwcam_studies throwcam_image_codecs)
