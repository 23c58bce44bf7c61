# libFuzzer targets (clang: scripts/fuzz.sh builds them with -fsanitize=fuzzer,address,undefined).
foreach(target study_loader calibration detector)
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_compile_options(${target}_fuzz PRIVATE ${THROWCAM_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(study_loader_fuzz PRIVATE throwcam::studies)
target_link_libraries(calibration_fuzz PRIVATE throwcam::studies)
target_link_libraries(detector_fuzz PRIVATE throwcam::imaging)
