# CGAL's exact intersection lives in this one file: its Boolean operations are slow to compile,
# and its flags (-frounding-math) stay off the rest of the engine.
add_library(polydem_cgal_overlap OBJECT force/overlap_area_cgal/cgal_overlap.cpp)
target_include_directories(polydem_cgal_overlap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polydem_cgal_overlap PRIVATE polydem_engine CGAL::CGAL)

# Built-in plugins, one folder per plugin (<kind>/<name>/), registered by builtin_plugins.cpp.
add_library(polydem_plugins STATIC
  builtin_plugins.cpp
  broadphase/brute_force/brute_force.cpp      broadphase/brute_force/register.cpp
  broadphase/sweep_and_prune/sweep_and_prune.cpp broadphase/sweep_and_prune/register.cpp
  broadphase/cell_list/cell_list.cpp          broadphase/cell_list/register.cpp
  narrowphase/exhaustive/exhaustive.cpp       narrowphase/exhaustive/register.cpp
  narrowphase/closest_feature/closest_feature.cpp narrowphase/closest_feature/register.cpp
  force/hooke/hooke.cpp                       force/hooke/register.cpp
  force/overlap_area/overlap_area.cpp         force/overlap_area/register.cpp
  force/overlap_area_cgal/overlap_area_cgal.cpp
  integrator/velocity_verlet/velocity_verlet.cpp integrator/velocity_verlet/register.cpp
  integrator/gear/gear.cpp                    integrator/gear/register.cpp
  source/fill_region/fill_region.cpp          source/fill_region/register.cpp
  source/common/shape_recipe.cpp              source/common/placement.cpp
  source/point_source/point_source.cpp        source/point_source/register.cpp
  source/rain/rain.cpp                        source/rain/register.cpp
  boundary/drain/drain.cpp                    boundary/drain/register.cpp
  boundary/box/box.cpp                        boundary/box/register.cpp
  probe/wall_force/wall_force.cpp             probe/wall_force/register.cpp
  output/thermo/thermo.cpp                    output/thermo/register.cpp
)
target_include_directories(polydem_plugins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polydem_plugins PUBLIC polydem_engine PRIVATE polydem_cgal_overlap)

# The example external plugin, and a twin built for a wrong ABI version that the loader must
# refuse (tests/core/test_registry.cpp uses both).
add_library(polydem_center_of_mass MODULE examples/center_of_mass/center_of_mass.cpp)
target_link_libraries(polydem_center_of_mass PRIVATE polydem_engine)
add_library(polydem_center_of_mass_wrong_abi MODULE examples/center_of_mass/center_of_mass.cpp)
target_compile_definitions(polydem_center_of_mass_wrong_abi PRIVATE POLYDEM_EXAMPLE_ABI=9999)
target_link_libraries(polydem_center_of_mass_wrong_abi PRIVATE polydem_engine)
set_target_properties(polydem_center_of_mass polydem_center_of_mass_wrong_abi PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
