throwcam_add_library(planner
  SOURCES objective.cc catch_objective.cc constraints.cc grid_search.cc pose_search.cc
          subset_search.cc
          mounting_tolerance.cc hardware.cc network.cc part_objective.cc
  DEPS throwcam::dynamics throwcam::imaging throwcam::prediction NLopt::nlopt)
