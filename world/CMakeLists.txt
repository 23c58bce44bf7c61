# The 3-D plant: primitives, meshes (Assimp), ray casting (Embree), surface colours.
throwcam_add_library(world
  SOURCES world.cc mesh_file.cc generated_plant.cc build.cc
  DEPS throwcam::core embree assimp::assimp)
