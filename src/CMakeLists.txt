# The vcrf library. Public headers live in include/vcrf; everything here, CGAL above all, is private.
add_library(vcrf_core
  surface/bezier_patch.cpp
  surface/nurbs_patch.cpp
  surface/nurbs_speed_bound.cpp
  surface/nurbs_second_derivative_bound.cpp
  part/part.cpp
  part/moved_part.cpp
  part/planner_surface.cpp
  part/part_io.cpp
  part/part_json.cpp
  surface/part_surface.cpp
  surface/patch_surface.cpp
  surface/mesh_surface.cpp
  surface/facet_turn_contact.cpp
  surface/axial_touch_bound.cpp
  surface/smoothed_mesh_surface.cpp
  surface/mesh_height_grid.cpp
  surface/tessellate.cpp
  surface/face_xy_inverse.cpp
  sampling/shadow_index.cpp
  sampling/sample_neighbours.cpp
  tool/cutter.cpp
  tool/tool_body.cpp
  planner/body_clearance.cpp
  verify/body_check.cpp
  rays/circular_ray.cpp
  rays/ray_batch.cpp
  rays/ray_batch_sse2.cpp
  rays/ray_batch_avx2.cpp
  planner/local_search.cpp
  planner/surface_search.cpp
  planner/local_tilt_limit.cpp
  planner/planner.cpp
  planner/footprint.cpp
  planner/full_grid.cpp
  planner/axial_clearance.cpp
  planner/pose_interference.cpp
  planner/plan_execution.cpp
  planner/orientation/orientation_rule.cpp
  planner/orientation/across_feed.cpp
  planner/orientation/curvature_matched.cpp
  planner/orientation/oriented_drop.cpp
  motion/part_region.cpp
  motion/raster_layout.cpp
  motion/cut_segments.cpp
  motion/links.cpp
  motion/plan_motion.cpp
  motion/adaptive_side_step.cpp
  motion/uniform_side_step.cpp
  motion/ball_side_step.cpp
  verify/motion.cpp
  motion/segment_refinement.cpp
  verify/penetration.cpp
  verify/depth_bound.cpp
  verify/verifier.cpp
  verify/face_samples.cpp
  verify/report_format.cpp
  verify/mesh_verifier.cpp
  verify/report_building.cpp
  simulate/tool_lower_sheet.cpp
  simulate/design_height.cpp
  simulate/covered_region.cpp
  simulate/simulate.cpp
  simulate/ridge.cpp
  io/atomic_file.cpp
  io/file_reading.cpp
  io/face_json.cpp
  io/surface_io.cpp
  io/toolpath_io.cpp
  io/mesh_import.cpp
  io/reader_process.cpp
  io/mesh_file_checks.cpp
  io/mesh_export.cpp
  post/fixed_number.cpp
  post/apt.cpp
  post/machine_io.cpp
  post/kinematics.cpp
  post/gcode.cpp
  post/rotary_runs.cpp
  post/block_subdivision.cpp
  io/viewer_export.cpp
  io/plot_data.cpp
  sweep/sweep_grid.cpp
  sweep/sweep_grid_json.cpp
  sweep/sweep_shard.cpp
  sweep/sweep_csv.cpp
  sweep/sweep_merge.cpp
)
add_library(vcrf::core ALIAS vcrf_core)
# The objects that instantiate CGAL (AABB trees, exact predicates): see VCRF_SANITIZE_CGAL_SOURCES.
set_source_files_properties(surface/mesh_height_grid.cpp
  verify/mesh_verifier.cpp PROPERTIES COMPILE_OPTIONS "${VCRF_UNINSTRUMENTED_OPTIONS}")
vcrf_precompile(vcrf_core)
# The batch rays' AVX2 instance is compiled for AVX2 and called only where the CPU has it
# (rays/ray_batch.cpp). Neither instance contracts into fused multiply-adds, so both give the same bits;
# -O2 even in a debug build (with the entry points flattened, nothing shared is emitted with AVX2).
# Their flags differ from the precompiled header's.
set_source_files_properties(rays/ray_batch_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off;-O2"
  SKIP_PRECOMPILE_HEADERS ON)
set_source_files_properties(rays/ray_batch_sse2.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-O2"
  SKIP_PRECOMPILE_HEADERS ON)
if(VCRF_UNINSTRUMENTED_OPTIONS)  # their flags differ from the precompiled header's
  set_source_files_properties(surface/mesh_height_grid.cpp
    verify/mesh_verifier.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
target_include_directories(vcrf_core
  PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vcrf_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json assimp::assimp vcrf_warnings)
# xsimd's headers only: its CMake target also links xtl, which Debian's xsimd does not need.
get_target_property(VCRF_XSIMD_INCLUDES xsimd INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(vcrf_core SYSTEM PRIVATE ${VCRF_XSIMD_INCLUDES})

# STEP and IGES import through OpenCASCADE. Its headers are seen by part/cad_import.cpp alone (an object
# library of its own, with OCCT's include directory as SYSTEM so that their warnings do not meet
# -Werror); its toolkits are linked privately.
set(VCRF_OCCT_TOOLKITS TKSTEP TKIGES TKXSBase TKShHealing TKTopAlgo TKBRep TKGeomBase TKG3d TKG2d TKMath TKernel)
set(VCRF_OCCT_TOOLKITS ${VCRF_OCCT_TOOLKITS} PARENT_SCOPE)
add_library(vcrf_cad_import OBJECT part/cad_import.cpp)
target_include_directories(vcrf_cad_import
  PRIVATE ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vcrf_cad_import SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(vcrf_cad_import PRIVATE Eigen3::Eigen vcrf_warnings)
target_sources(vcrf_core PRIVATE $<TARGET_OBJECTS:vcrf_cad_import>)
target_link_libraries(vcrf_core PRIVATE ${VCRF_OCCT_TOOLKITS})
