# sim: the world as a function of time (crowd through libsumo, bodies and gait,
# static scene description and its triangles, ground truth). SUMO and Assimp
# (the scene's mesh files, static_mesh.cc) stay private.
find_package(assimp REQUIRED)
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sim STATIC ${sim_sources})
target_link_libraries(sim PUBLIC base PRIVATE SUMO::libsumocpp assimp::assimp)
