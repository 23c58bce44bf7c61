add_library(throwcam_core INTERFACE)
add_library(throwcam::core ALIAS throwcam_core)
target_include_directories(throwcam_core INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(throwcam_core INTERFACE Eigen3::Eigen Threads::Threads)
