unthrottled_add_library(analysis
  floquet.cc
  discrete_floquet.cc
  controllability.cc
  spatial_floquet.cc
  spatial_controllability.cc)
target_link_libraries(unthrottled_analysis PUBLIC unthrottled::controller unthrottled::sim
                      PRIVATE unthrottled::parallel)
