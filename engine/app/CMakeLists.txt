add_executable(polydem main.cpp bench.cpp export_command.cpp progress.cpp plugin_listing.cpp)
target_link_libraries(polydem PRIVATE polydem_plugins)
# Where `polydem export` finds the translators when POLYDEM_VALIDATION_DIR is not set.
target_compile_definitions(polydem PRIVATE POLYDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# build/polydem, where the README says it is.
set_target_properties(polydem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
