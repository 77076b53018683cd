legsim_test(test_shell
  SOURCES test_shell_element.cpp test_shell_kernel.cpp test_shell_dynamics.cpp test_foam.cpp test_foam_full.cpp test_foam_batch.cpp
    test_shell_input.cpp
  LIBS legsim_engine legsim_io)
