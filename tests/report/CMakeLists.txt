legsim_test(test_report
  SOURCES ../injury/result_fixture.cpp png_reader.cpp test_report.cpp test_browser.cpp
    test_table.cpp
  LIBS legsim_report legsim_injury Eigen3::Eigen ZLIB::ZLIB)
target_include_directories(test_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../injury)
