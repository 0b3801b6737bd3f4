# Planar geometry of upright boxes, shared by the scenario checks and the world.
add_library(fleet_geometry STATIC planar_geometry.cc)
target_include_directories(fleet_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fleet_geometry PUBLIC PkgConfig::EIGEN)
fleet_warnings(fleet_geometry)
