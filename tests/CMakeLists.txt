throwcam_add_test(dynamics_test
  SOURCES dynamics/cvode_integrator_test.cc dynamics/launch_test.cc dynamics/rigid_body_test.cc
  DEPS throwcam::dynamics)
throwcam_add_test(imaging_test
  SOURCES imaging/camera_test.cc imaging/sphere_projection_test.cc imaging/sphere_model_test.cc
          imaging/trajectory_errors_test.cc
          imaging/reconstruction_test.cc imaging/error_model_test.cc imaging/detector_test.cc
          imaging/pixel_coverage_test.cc imaging/rig_test.cc imaging/error_budget_test.cc
          imaging/part_image_test.cc imaging/part_pose_test.cc
  DEPS throwcam::imaging opencv_core opencv_calib3d)
throwcam_add_test(studies_test
  SOURCES studies/study_loader_test.cc studies/calibration_file_test.cc studies/image_header_test.cc
          studies/csv_table_test.cc studies/plan_file_test.cc studies/observed_track_file_test.cc
          studies/recorded_flights_test.cc
          studies/private_files_test.cc
  DEPS throwcam::studies opencv_core opencv_imgcodecs opencv_calib3d)
throwcam_add_test(app_test
  SOURCES app/cli_test.cc app/prediction_cli_test.cc app/commands_test.cc app/view_cli_test.cc
          app/spawn_test.cc app/track_stamps_test.cc app/calibrate_rig_cli_test.cc
          app/network_cli_test.cc app/parts_cli_test.cc
  DEPS throwcam::core throwcam_app z
  COST 10)
# It runs both executables.
add_dependencies(app_test throwcam throwcam_predict)
throwcam_add_test(planner_test
  SOURCES planner/grid_search_test.cc planner/pose_search_test.cc planner/objective_test.cc
          planner/mounting_tolerance_test.cc planner/catch_objective_test.cc
          planner/network_test.cc
  DEPS throwcam::planner)
throwcam_add_test(prediction_test
  SOURCES prediction/predictors_test.cc prediction/catch_filter_test.cc
          prediction/flight_sensitivity_test.cc prediction/real_stamps_test.cc
          prediction/part_filter_test.cc
  DEPS throwcam::prediction)
throwcam_add_test(bilstm_test
  SOURCES prediction/bilstm_test.cc
  DEPS throwcam::prediction_bilstm)
throwcam_add_test(architecture_test
  SOURCES architecture_test.cc
  DEPS throwcam::core)
target_compile_definitions(architecture_test PRIVATE
  THROWCAM_LINKS_FILE="${PROJECT_BINARY_DIR}/library_links.txt")
throwcam_add_test(workflows_test
  SOURCES workflows/observe_test.cc workflows/dataset_test.cc workflows/grid_run_test.cc
          workflows/plan_test.cc workflows/calibrate_noise_test.cc workflows/check_model_test.cc
          workflows/checkpoint_test.cc workflows/occlusion_test.cc workflows/shard_test.cc
          workflows/scene_view_test.cc workflows/real_stamps_estimate_test.cc
          workflows/identify_test.cc workflows/cross_validate_test.cc workflows/calibrate_rig_test.cc
          workflows/network_test.cc
  DEPS throwcam::workflows opencv_calib3d
  COST 5)
throwcam_add_test(world_test
  SOURCES world/world_test.cc
  DEPS throwcam::world)

# The splitting tutorial's sharding examples (Slurm job array, GNU parallel), run as written: in the Release
# build only, where they are fast; the sanitizer builds cover merge through the CLI tests.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME Examples.ShardingWithSlurmAndGnuParallel
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/sharding_examples_test.sh
                   $<TARGET_FILE_DIR:throwcam> ${PROJECT_SOURCE_DIR})
endif()

# The pytest suites that drive the throwcam executable, in the Release build only (one run is
# enough; the sanitizer builds cover the commands through the CLI tests).
function(throwcam_add_pytest name folder timeout)
  if(CMAKE_BUILD_TYPE STREQUAL "Release" AND Python_EXECUTABLE)
    add_test(NAME ${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
    set_tests_properties(${name} PROPERTIES
      TIMEOUT ${timeout}
      ENVIRONMENT "THROWCAM_EXE=$<TARGET_FILE:throwcam>;THROWCAM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endfunction()

# The 3-D page of `throwcam view` in headless Chromium (DevTools protocol over a pipe).
throwcam_add_pytest(Browser.ViewPage browser 600)
# throwcam export read back as a robot would (PyYAML, ast, xml.etree; no ROS needed).
throwcam_add_pytest(Robot.ExportRoundTrips robot 300)
# A 180-degree fisheye end to end (check-model, observe, plan, export): the image pipeline at
# 1920 x 1200 is slow under the sanitizers, which cover the lens model through the unit tests.
throwcam_add_pytest(Lens.FisheyeEndToEnd lens 600)
