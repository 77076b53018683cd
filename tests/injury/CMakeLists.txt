legsim_test(test_injury
  SOURCES result_fixture.cpp test_stress.cpp test_vibration.cpp test_readers.cpp test_local.cpp test_global.cpp
          test_load_path.cpp
  LIBS legsim_injury Eigen3::Eigen)
