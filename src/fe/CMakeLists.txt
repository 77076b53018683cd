file(GLOB fe_sources CONFIGURE_DEPENDS *.cpp)
add_library(legsim_fe STATIC ${fe_sources})
target_link_libraries(legsim_fe PUBLIC legsim_core legsim_options)
# The one-point foam kernel exists twice, element by element (foam.cpp) and W elements at a time
# (foam_batch.cpp), and the two must agree to the bit. Without contraction into fused
# multiply-adds both do exactly the rounded operations their source says, whatever the compiler
# chooses to vectorise.
set_source_files_properties(foam.cpp foam_batch.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
