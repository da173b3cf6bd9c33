# One GoogleTest program; the layout under tests/ mirrors engine/ and plugins/, one test file per
# source file. Each test is its own CTest test (gtest_discover_tests).
include(GoogleTest)

add_executable(polydem_tests
  support/case_run.cpp
  core/test_params.cpp
  core/test_shape_library.cpp
  core/test_shape_library_cgal.cpp
  core/test_contact_table.cpp
  core/test_spatial_order.cpp
  core/test_posed_corners.cpp
  core/test_state_stream.cpp
  core/test_world_state.cpp
  core/test_registry.cpp
  sched/test_thread_pool.cpp
  sched/test_sharing_policy.cpp
  case/test_case_reader.cpp
  case/test_case_fingerprint.cpp
  case/test_case_reader_fuzz_findings.cpp
  sim/test_determinism.cpp
  sim/test_sort_bodies.cpp
  sim/test_settle.cpp
  sim/test_blow_up.cpp
  sim/test_resume.cpp
  sim/test_ordered_pass.cpp
  io/test_run_report.cpp
  io/test_checkpoint_format.cpp
  io/test_csv_series.cpp
  io/test_json_text.cpp
  geom/test_polygon_distance.cpp
  geom/test_crossing_overlap.cpp
  core/test_sin_cos.cpp
  geom/test_polygon_overlap.cpp
  app/test_cli.cpp
  app/test_resume_cli.cpp
  cases/test_heptagons_in_box.cpp
  plugins/broadphase/brute_force/test_brute_force.cpp
  plugins/broadphase/test_broadphase_twins.cpp
  plugins/force/hooke/test_hooke.cpp
  plugins/force/test_force_law_conformance.cpp
  plugins/integrator/gear/test_gear.cpp
  plugins/force/overlap_area/test_overlap_area.cpp
  plugins/force/overlap_area/test_overlap_area_law.cpp
  plugins/source/fill_region/test_fill_region.cpp
  plugins/source/point_source/test_point_source.cpp
  plugins/source/rain/test_rain.cpp
  plugins/source/particle/test_particle.cpp
  plugins/source/file/test_file_source.cpp
  export/test_model_export.cpp
  plugins/boundary/drain/test_drain.cpp
  plugins/output/vtk/test_vtk_output.cpp
  plugins/probe/base_pressure/test_base_pressure.cpp
  plugins/probe/stress_field/test_stress_field.cpp
)
target_include_directories(polydem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polydem_tests PRIVATE polydem_plugins GTest::gtest_main CGAL::CGAL
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(polydem_tests PRIVATE
  POLYDEM_BINARY="$<TARGET_FILE:polydem>"
  POLYDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  POLYDEM_EXAMPLE_PLUGIN="$<TARGET_FILE:polydem_center_of_mass>"
  POLYDEM_WRONG_ABI_PLUGIN="$<TARGET_FILE:polydem_center_of_mass_wrong_abi>")
add_dependencies(polydem_tests polydem polydem_center_of_mass polydem_center_of_mass_wrong_abi)
# The tests that run more than one thread (the pool itself, the 1/2/4-thread determinism checks,
# the twins and cases run on a pool, the program run with --threads 2) carry the label
# `threads`: the tsan preset runs just those (ctest -L threads). Two discoveries of one program,
# split by the same gtest filter, so every test is in exactly one of them.
set(polydem_threaded_tests "*ThreadPool*:Determinism.*:HeptagonsInBox.*:PointSource.SameSeedSamePour:\
BruteForce.FindsExactlyTheOverlappingBoxes:SweepAndPrune.*:CellList.*:Cli.RunWritesSummaryAndFinalCsv:\
Cli.BenchPrintsItsJson:Cli.StepsSharedOrAloneEndInTheSameState:SortBodies.SortedRunsAreTheSameOnAnyThreadCount")
# Sanitizers slow the engine down (ASan about 3x, TSan 5 to 15x), and the 1/2/4-thread runs are
# the longest tests, so their limit grows with the build rather than failing as timeouts.
if(POLYDEM_SANITIZE)
  set(polydem_test_timeout 1800)
else()
  set(polydem_test_timeout 300)
endif()
gtest_discover_tests(polydem_tests TEST_FILTER "${polydem_threaded_tests}"
                     DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${polydem_test_timeout} LABELS threads)
gtest_discover_tests(polydem_tests TEST_FILTER "-${polydem_threaded_tests}"
                     DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${polydem_test_timeout})

# The README's default case end to end: pour, settle, weight on the floor, ParaView series, the
# paper's figures. About two minutes; label `heap` (ctest -L heap runs it alone).
add_test(NAME HeapSmall.PourSettleFiguresAndParaView
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_heap_small_figures.py
                 $<TARGET_FILE:polydem> ${CMAKE_SOURCE_DIR})
set_tests_properties(HeapSmall.PourSettleFiguresAndParaView PROPERTIES TIMEOUT 1200 LABELS heap)

# The validation's quick suites in all four codes (the peers are Debian packages: yade, liggghts,
# lammps). About a minute and a half together; label `validation`. The full suites are
# `validation/run heap_discs` and `heap_polygons` (validation/README.md).
add_test(NAME Validation.Elementary
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/validation/run elementary
                 --out ${CMAKE_BINARY_DIR}/validation/elementary)
add_test(NAME Validation.HeapDiscsTiny
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/validation/run heap_discs --seeds 2 --particles 300
                 --out ${CMAKE_BINARY_DIR}/validation/heap_discs_tiny)
set_tests_properties(Validation.Elementary Validation.HeapDiscsTiny PROPERTIES
  ENVIRONMENT "POLYDEM=$<TARGET_FILE:polydem>" TIMEOUT 1200 LABELS validation RUN_SERIAL TRUE)
# The dip study's statistics against synthetic ensembles of known truth (a few seconds).
add_test(NAME Validation.ProfileStatistics
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_profiles.py)
# The same comparison on real ensembles: 16 pours of 1000 heptagons against 16 more, and changed
# by a dip, an excess and a wider footprint (the committed records; a few seconds).
add_test(NAME Validation.ProfileComparison
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_profile_comparison.py)
# The dip study's pipeline on a tiny ensemble (4 seeds of 200 heptagons for each construction):
# runs, the skip of finished runs on a second call, the statistics and the report. The study
# itself is `validation/run dip` (validation/README.md).
add_test(NAME Validation.DipTiny
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_dip_tiny.py
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/validation/dip_tiny)
# The dip_where study's pipeline: the base and one choice, 4 seeds of 200 heptagons each.
add_test(NAME Validation.DipWhereTiny
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_dip_where_tiny.py
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/validation/dip_where_tiny)
# The heap_polygons suite's pipeline: 2 seeds of 150 heptagons in polydem and as clumps in LAMMPS
# and YADE; its rows, records and resumption (not the agreement, which 150 grains cannot judge).
add_test(NAME Validation.HeapPolygonsTiny
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_heap_polygons_tiny.py
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/validation/heap_polygons_tiny)
set_tests_properties(Validation.DipTiny Validation.DipWhereTiny Validation.HeapPolygonsTiny PROPERTIES
  ENVIRONMENT "POLYDEM=$<TARGET_FILE:polydem>" TIMEOUT 1200 LABELS validation RUN_SERIAL TRUE)
# Issue 30's clumps: a convex polygon as overlapping discs for the peers, against references the
# test computes (closed-form medial axes, Monte-Carlo areas, brute-force distances); a few seconds.
add_test(NAME Validation.ClumpGeometry COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_clumps.py)
# Issue 30's clumps in the peers: 20 heptagons exported as rigid clumps of 12 discs, poured by
# LAMMPS (fix rigid/small), YADE (clumps) and LIGGGHTS (fix multisphere) until at rest, checked
# against the model (count, plane, mass and inertia, the floor carrying the weight). About 15 s each.
add_test(NAME Validation.LammpsClumps COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_lammps_clumps.py)
add_test(NAME Validation.YadeClumps COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_yade_clumps.py)
add_test(NAME Validation.LiggghtsClumps COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_liggghts_clumps.py)
set_tests_properties(Validation.LammpsClumps Validation.YadeClumps Validation.LiggghtsClumps PROPERTIES
  ENVIRONMENT "POLYDEM=$<TARGET_FILE:polydem>" TIMEOUT 600 LABELS validation)
# The validation's copy of polydem for its long runs loads nothing from build/ (a few seconds).
add_test(NAME Validation.FrozenBinary COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_freeze_polydem.py)
set_tests_properties(Validation.FrozenBinary PROPERTIES ENVIRONMENT "POLYDEM=$<TARGET_FILE:polydem>")
add_subdirectory(fuzz)
# docs/plugins.md's generated part is what `polydem plugins` prints (scripts/plugins_doc.py).
add_test(NAME Docs.PluginsListIsGenerated
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/plugins_doc.py --check --polydem $<TARGET_FILE:polydem>)

# The Python module's tests (pytest; tests/python/), one CTest test per file, label `python`:
# each checks the module against `polydem run` of the same case. --confcutdir: no conftest.py of
# a folder above the tests (a stray one in /tmp, say) is loaded. The sanitizer presets build no
# module (an instrumented extension cannot load into Debian's uninstrumented interpreter).
if(POLYDEM_PYTHON)
  foreach(name same_bits errors state_and_commands interrupt_and_resume examples)
    add_test(NAME Python.${name}
             COMMAND ${POLYDEM_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider
                     --confcutdir=${CMAKE_CURRENT_SOURCE_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(Python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${POLYDEM_PYTHON_DIR};POLYDEM=$<TARGET_FILE:polydem>" TIMEOUT 600 LABELS python)
  endforeach()
endif()
