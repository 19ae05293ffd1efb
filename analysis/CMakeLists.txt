add_library(analysis
  floquet.cc
  controllability.cc)
target_link_libraries(analysis PUBLIC controller sim)
