legsim_test(test_anatomy SOURCES test_params.cpp test_geometry.cpp test_output.cpp test_flesh.cpp
  test_body.cpp
  LIBS legsim_anatomy)
