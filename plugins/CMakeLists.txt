# CGAL's exact intersection lives in this one file: its Boolean operations are slow to compile,
# and its flags (-frounding-math) stay off the rest of the engine.
add_library(polydem_cgal_overlap OBJECT force/overlap_area_cgal/cgal_overlap.cpp)
target_include_directories(polydem_cgal_overlap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polydem_cgal_overlap PRIVATE polydem_engine CGAL::CGAL)

# The VTK writers, likewise in one file, so VTK's many include paths stay there.
add_library(polydem_vtk_output OBJECT output/vtk/vtk_output.cpp)
target_include_directories(polydem_vtk_output PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polydem_vtk_output PRIVATE polydem_engine VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc VTK::IOCore VTK::IOXML)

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
  source/particle/particle.cpp                source/particle/register.cpp
  source/file/file_source.cpp                 source/file/register.cpp
  boundary/drain/drain.cpp                    boundary/drain/register.cpp
  boundary/box/box.cpp                        boundary/box/register.cpp
  probe/wall_force/wall_force.cpp             probe/wall_force/register.cpp
  probe/base_pressure/base_pressure.cpp       probe/base_pressure/register.cpp
  probe/stress_field/stress_field.cpp         probe/stress_field/register.cpp
  output/thermo/thermo.cpp                    output/thermo/register.cpp
  output/particles_csv/particles_csv.cpp      output/particles_csv/register.cpp
  output/contacts_csv/contacts_csv.cpp        output/contacts_csv/register.cpp
  output/vtk/register.cpp
)
target_include_directories(polydem_plugins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polydem_plugins PUBLIC polydem_engine PRIVATE polydem_cgal_overlap polydem_vtk_output)

# The example external plugin, and a twin built for a wrong ABI version that the loader must
# refuse (tests/core/test_registry.cpp uses both).
add_library(polydem_center_of_mass MODULE examples/center_of_mass/center_of_mass.cpp)
target_link_libraries(polydem_center_of_mass PRIVATE polydem_engine)
add_library(polydem_center_of_mass_wrong_abi MODULE examples/center_of_mass/center_of_mass.cpp)
target_compile_definitions(polydem_center_of_mass_wrong_abi PRIVATE POLYDEM_EXAMPLE_ABI=9999)
target_link_libraries(polydem_center_of_mass_wrong_abi PRIVATE polydem_engine)
set_target_properties(polydem_center_of_mass polydem_center_of_mass_wrong_abi PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
