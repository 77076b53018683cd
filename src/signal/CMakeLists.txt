add_library(legsim_signal STATIC cfc.cpp resample.cpp iso18571.cpp spectrum.cpp)
target_link_libraries(legsim_signal PUBLIC legsim_core legsim_options)
