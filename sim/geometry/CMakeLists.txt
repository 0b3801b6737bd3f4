# Planar geometry of upright boxes, shared by the scenario checks and the world,
# and horizontal rays against upright boxes and capsules (the world's sensor).
add_library(fleet_geometry STATIC planar_geometry.cc upright_ray.cc)
fleet_part_include(fleet_geometry sim)
target_link_libraries(fleet_geometry PUBLIC PkgConfig::EIGEN)
fleet_warnings(fleet_geometry)
