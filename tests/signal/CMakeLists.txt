legsim_test(test_signal SOURCES test_cfc.cpp test_resample.cpp test_iso18571.cpp test_spectrum.cpp LIBS legsim_signal)
