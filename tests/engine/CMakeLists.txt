legsim_test(test_engine
  SOURCES test_hex8.cpp test_hex8_kernel.cpp test_dynamics.cpp test_j2.cpp test_threads.cpp
    test_step_control.cpp
  LIBS legsim_engine legsim_io)
