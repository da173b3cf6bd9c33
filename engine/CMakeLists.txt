# The engine library: data, scheduler, case reader, step loop, writers. Shared, so that plugin
# libraries loaded at run time link against the same engine the program uses.
add_library(polydem_engine SHARED
  core/params.cpp
  core/particle_store.cpp
  core/spatial_order.cpp
  core/registry.cpp
  core/stages.cpp
  core/contact_table.cpp
  core/contact_rows.cpp
  core/shape_library.cpp
  core/posed_corners.cpp
  core/state_stream.cpp
  core/world_state.cpp
  core/energy.cpp
  sched/thread_pool.cpp
  case/case_error.cpp
  case/case_reader.cpp
  case/case_fingerprint.cpp
  geom/bounding_box.cpp
  geom/disc_contacts.cpp
  geom/polygon_distance.cpp
  geom/shape_generator.cpp
  geom/polygon_overlap.cpp
  geom/crossing_overlap.cpp
  sim/simulation.cpp
  sim/fused_pass.cpp
  sim/ordered_pass.cpp
  sim/stage_table.cpp
  sim/simulation_state.cpp
  sim/case_run.cpp
  sim/run_report.cpp
  sim/checkpoint_directory.cpp
  io/atomic_file.cpp
  io/particle_tables.cpp
  io/csv_series.cpp
  io/json_text.cpp
  io/checkpoint_format.cpp
  io/output_lock.cpp
  io/result_table_csv.cpp
  io/run_log.cpp
  export/model_export.cpp
  core/simd_check.cpp
)
# The check that this CPU has the instructions the build chose must itself run on any x86-64.
set_source_files_properties(core/simd_check.cpp PROPERTIES COMPILE_OPTIONS "-mno-avx")
target_include_directories(polydem_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
target_link_libraries(polydem_engine PUBLIC Eigen3::Eigen Boost::thread Threads::Threads ${CMAKE_DL_LIBS})
# The engine's own calls to its exported functions (warm_overlap_geometry to overlap_at_crossings,
# the step to the contact table) may be inlined: no plugin replaces an engine symbol, and without
# this flag GCC must assume one might, for every call inside a shared library.
target_compile_options(polydem_engine PRIVATE -fno-semantic-interposition)
