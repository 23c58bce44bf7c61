throwcam_add_library(dynamics
  SOURCES object.cc launch.cc flight_model.cc cvode_integrator.cc flight_sensitivity.cc
          model_error.cc rigid_body.cc adams_cvode.cc
          erk_integrator.cc
  DEPS throwcam::core SUNDIALS::cvodes_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
