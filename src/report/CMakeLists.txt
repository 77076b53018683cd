add_library(legsim_report STATIC report.cpp report_data.cpp report_script.cpp report_command.cpp
  table.cpp)
target_link_libraries(legsim_report PUBLIC legsim_injury legsim_signal legsim_core legsim_options
  nlohmann_json::nlohmann_json CLI11::CLI11)
# Debian's libjs-chart.js and libjs-three; inlined into every report so it opens offline.
target_compile_definitions(legsim_report PRIVATE
  LEGSIM_CHARTJS_PATH="/usr/share/javascript/chart.js/chart.min.js"
  LEGSIM_THREEJS_PATH="/usr/share/javascript/three/build/three.min.js")
