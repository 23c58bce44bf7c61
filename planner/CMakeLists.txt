throwcam_add_library(planner
  SOURCES objective.cc constraints.cc grid_search.cc
  DEPS throwcam::dynamics throwcam::imaging)
