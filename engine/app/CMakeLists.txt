add_executable(polydem main.cpp bench.cpp progress.cpp plugin_listing.cpp)
target_link_libraries(polydem PRIVATE polydem_plugins)
# build/polydem, where the README says it is.
set_target_properties(polydem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
