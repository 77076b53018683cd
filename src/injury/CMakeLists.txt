# The default thresholds live in data/injury/criteria.yaml; they are compiled in so that a result
# folder can be assessed from anywhere, and a user file with the same layout overrides them.
set(criteria_yaml ${PROJECT_SOURCE_DIR}/data/injury/criteria.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${criteria_yaml})
file(READ ${criteria_yaml} LEGSIM_CRITERIA_YAML)
configure_file(criteria_embedded.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/criteria_embedded.cpp @ONLY)

add_library(legsim_injury STATIC
  result_reader.cpp stress.cpp criteria.cpp local.cpp global.cpp load_path.cpp assess.cpp vibration.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/criteria_embedded.cpp)
target_link_libraries(legsim_injury PUBLIC legsim_signal legsim_core legsim_options
  nlohmann_json::nlohmann_json yaml-cpp fmt::fmt)
