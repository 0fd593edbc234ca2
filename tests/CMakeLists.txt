find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one file per algorithm, mirroring src/.
add_executable(vcrf_tests
  surface/bezier_patch_test.cpp
  surface/nurbs_patch_test.cpp
  io/mesh_export_test.cpp
  surface/mesh_surface_test.cpp
  surface/facet_turn_contact_test.cpp
  surface/axial_touch_bound_test.cpp
  surface/smoothed_mesh_surface_test.cpp
  surface/mesh_height_grid_test.cpp
  surface/tessellate_part_test.cpp
  rays/circular_ray_test.cpp
  rays/ray_batch_test.cpp
  planner/drop_closed_form_test.cpp
  planner/tilt_closed_form_test.cpp
  planner/local_tilt_limit_test.cpp
  planner/footprint_test.cpp
  planner/local_search_test.cpp
  sampling/shadow_index_test.cpp
  planner/paper_surfaces_test.cpp
  planner/random_patches_test.cpp
  planner/parallel_plan_test.cpp
  planner/retilt_and_axial_gap_test.cpp
  planner/tool_body_test.cpp
  planner/drop_only_test.cpp
  planner/warm_starts_test.cpp
  planner/final_check_test.cpp
  verify/exhaustive_search_test.cpp
  verify/mesh_exhaustive_search_test.cpp
  verify/depth_bound_test.cpp
  planner/orientation_policy_test.cpp
  motion/segment_refinement_test.cpp
  io/toolpath_io_test.cpp
  io/surface_io_test.cpp
  io/face_json_test.cpp
  io/reader_process_test.cpp
  verifier_test.cpp
  mesh_verifier_test.cpp
  verify/motion_test.cpp
  verify/part_verifier_test.cpp
  verify/face_samples_test.cpp
  post/machine_test.cpp
  post/kinematics_test.cpp
  post/gcode_test.cpp
  post/apt_test.cpp
  post/paper_run_round_trip_test.cpp
  post/motion_replay_test.cpp
  simulate/tool_lower_sheet_test.cpp
  simulate/simulate_test.cpp
  simulate/part_simulate_test.cpp
  simulate/ridge_test.cpp
  motion/adaptive_side_step_test.cpp
  motion/uniform_side_step_test.cpp
  motion/ball_side_step_test.cpp
  io/viewer_export_test.cpp
  sweep/sweep_grid_test.cpp
  sweep/sweep_shard_test.cpp
  sweep/sweep_merge_test.cpp
  motion/plan_motion_test.cpp

  part/faces_plan_test.cpp
  hostile/mesh_file_checks_test.cpp
  hostile/hostile_input_test.cpp
  hostile/interrupted_write_test.cpp
  hostile/fuzz_findings_test.cpp)
target_include_directories(vcrf_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
# Only the tests that read files of the repository see its path (the other objects stay the same in
# every checkout, so a compiler cache shares them).
set_source_files_properties(post/machine_test.cpp post/paper_run_round_trip_test.cpp post/gcode_test.cpp
  post/apt_test.cpp hostile/fuzz_findings_test.cpp PROPERTIES COMPILE_DEFINITIONS VCRF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# CGAL only for the oracle of mesh_height_grid_test (an AABB-tree ray cast).
target_link_libraries(vcrf_tests PRIVATE vcrf::core CGAL::CGAL GTest::gtest GTest::gtest_main vcrf_warnings)
set_source_files_properties(surface/mesh_height_grid_test.cpp PROPERTIES COMPILE_OPTIONS "${VCRF_UNINSTRUMENTED_OPTIONS}")
vcrf_precompile(vcrf_tests <gtest/gtest.h>)
# Flags of their own (clang refuses a precompiled header built without them).
set_source_files_properties(post/machine_test.cpp post/paper_run_round_trip_test.cpp post/gcode_test.cpp
  post/apt_test.cpp hostile/fuzz_findings_test.cpp surface/mesh_height_grid_test.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
gtest_discover_tests(vcrf_tests DISCOVERY_TIMEOUT 60)

# Random and hostile geometry (issue 10 items 5 and 6): property tests over random parts, cutters and
# footprints (seeds from VCRF_PROPERTY_SEED / VCRF_PROPERTY_CASES for long runs by hand: tests/property/),
# and the hostile shapes (tests/geometry/). Their own binary, so that a long run by hand needs no other.
add_executable(vcrf_geometry_tests
  property/plan_properties_test.cpp
  property/metamorphic_test.cpp
  geometry/hostile_geometry_test.cpp)
target_include_directories(vcrf_geometry_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vcrf_geometry_tests PRIVATE vcrf::core GTest::gtest GTest::gtest_main vcrf_warnings)
vcrf_precompile(vcrf_geometry_tests <gtest/gtest.h>)
gtest_discover_tests(vcrf_geometry_tests DISCOVERY_TIMEOUT 60)

# Planning allocates nothing a position (issue 13): its own binary, since it replaces operator new to count.
add_executable(vcrf_allocation_tests allocation/plan_allocation_test.cpp)
target_link_libraries(vcrf_allocation_tests PRIVATE vcrf::core GTest::gtest GTest::gtest_main vcrf_warnings)
gtest_discover_tests(vcrf_allocation_tests DISCOVERY_TIMEOUT 60)

# End to end: the command line, as a user runs it.
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/end_to_end.sh)
add_test(NAME cli_mesh_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mesh_end_to_end.sh)
add_test(NAME cli_verify_motion
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/verify_motion.sh)
add_test(NAME cli_bad_mesh
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_mesh.sh)
add_test(NAME cli_body
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/body.sh)
add_test(NAME cli_bad_input
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh)
add_test(NAME cli_motion
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/motion.sh)
add_test(NAME cli_post
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> MACHINES=${PROJECT_SOURCE_DIR}/docs/machines
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/post.sh)
add_test(NAME cli_plot
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot.sh)
add_test(NAME cli_bench
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench.sh)
add_test(NAME cli_sweep
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep.sh)
add_test(NAME cli_file_errors
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/file_errors.sh)
add_test(NAME cli_scallop
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/scallop.sh)
add_test(NAME cli_baselines
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/baselines.sh)
add_test(NAME cli_orientation
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/orientation.sh)
add_test(NAME cli_compare
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare.sh)
# Every vcrf command shown in README.md, docs/*.md and meshes/README.md runs (tests/cli/docs_commands.py
# says which are run, which are synopses, and the markers that mark a command as failing or skipped).
add_test(NAME docs_commands
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs_commands.py --vcrf $<TARGET_FILE:vcrf> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_commands PROPERTIES TIMEOUT 1200)
add_test(NAME cli_smooth_tolerance
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> MESHES=${PROJECT_SOURCE_DIR}/meshes
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/smooth_tolerance.sh)
add_test(NAME cli_messages
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> MESHES=${PROJECT_SOURCE_DIR}/meshes bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/messages.sh)
add_test(NAME cli_hostile
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile.sh)
# Faults while writing (issue 10 item 7): unwritable outputs, full disks, closed pipes, SIGINT/SIGTERM.
add_test(NAME cli_faults
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> ROOT=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults.sh)

# STEP and IGES import: its own binary, the only test code that sees OpenCASCADE (SYSTEM headers, its
# toolkits linked privately); the tests write their STEP and IGES files through OCCT.
add_executable(vcrf_cad_import_tests part/cad_import_test.cpp)
target_include_directories(vcrf_cad_import_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vcrf_cad_import_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(vcrf_cad_import_tests PRIVATE vcrf::core ${VCRF_OCCT_TOOLKITS} TKPrim TKBO TKGeomAlgo
  GTest::gtest GTest::gtest_main vcrf_warnings)
vcrf_precompile(vcrf_cad_import_tests <gtest/gtest.h>)
gtest_discover_tests(vcrf_cad_import_tests DISCOVERY_TIMEOUT 60)

# The CAD parts the command-line tests plan on, written through OCCT (tests/part/write_cad_samples.cpp).
add_executable(vcrf_write_cad_samples part/write_cad_samples.cpp)
target_include_directories(vcrf_write_cad_samples PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vcrf_write_cad_samples SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(vcrf_write_cad_samples PRIVATE vcrf::core ${VCRF_OCCT_TOOLKITS} TKGeomAlgo vcrf_warnings)
add_test(NAME cli_parts
  COMMAND ${CMAKE_COMMAND} -E env VCRF=$<TARGET_FILE:vcrf> WRITE_CAD=$<TARGET_FILE:vcrf_write_cad_samples>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/parts.sh)

# The long command-line scripts start first (ctest runs the costliest first; a fresh build has no
# timings of its own, and declaration order would leave them for the end, alone on one core). The
# costs are their seconds in a Release run on 2 cores (2026-12-21); the sanitized run's longest are
# cli_hostile and cli_faults, which these also put first there.
set_tests_properties(docs_commands PROPERTIES COST 160)
set_tests_properties(cli_mesh_end_to_end PROPERTIES COST 140)
set_tests_properties(cli_end_to_end PROPERTIES COST 136)
set_tests_properties(cli_parts PROPERTIES COST 73)
set_tests_properties(cli_plot PROPERTIES COST 58)
set_tests_properties(cli_sweep cli_motion PROPERTIES COST 30)
set_tests_properties(cli_faults PROPERTIES COST 26)
set_tests_properties(cli_bench PROPERTIES COST 24)
set_tests_properties(cli_hostile cli_scallop cli_baselines cli_body cli_messages cli_bad_mesh PROPERTIES COST 10)
