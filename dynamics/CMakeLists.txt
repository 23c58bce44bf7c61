throwcam_add_library(dynamics
  SOURCES object.cc launch.cc flight_model.cc cvode_integrator.cc erk_integrator.cc
  DEPS throwcam::core SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
