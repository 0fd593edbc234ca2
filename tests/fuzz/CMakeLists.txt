# libFuzzer targets, one per reader of outside data (docs/hostile-inputs.md "Fuzzing"). Clang only.
# The readers' sources are compiled again here with libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link) plus AddressSanitizer and UndefinedBehaviorSanitizer, into a static
# library of their own: each target links only the objects its reader needs, and no CGAL.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VCRF_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(VCRF_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

set(src ${PROJECT_SOURCE_DIR}/src)
add_library(vcrf_fuzz_readers STATIC
  ${src}/io/file_reading.cpp
  ${src}/io/atomic_file.cpp
  ${src}/io/face_json.cpp
  ${src}/io/surface_io.cpp
  ${src}/part/part_json.cpp
  ${src}/part/part.cpp
  ${src}/surface/bezier_patch.cpp
  ${src}/surface/nurbs_patch.cpp
  ${src}/surface/nurbs_speed_bound.cpp
  ${src}/surface/nurbs_second_derivative_bound.cpp
  ${src}/io/mesh_import.cpp
  ${src}/io/reader_process.cpp
  ${src}/io/mesh_file_checks.cpp
  ${src}/io/toolpath_io.cpp
  ${src}/tool/cutter.cpp
  ${src}/post/machine_io.cpp
  ${src}/sweep/sweep_grid.cpp
  ${src}/sweep/sweep_grid_json.cpp
  ${src}/part/cad_import.cpp)
target_include_directories(vcrf_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/include ${src})
target_include_directories(vcrf_fuzz_readers SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(vcrf_fuzz_readers PUBLIC -fsanitize=fuzzer-no-link ${VCRF_FUZZ_SANITIZERS})
target_compile_options(vcrf_fuzz_readers PRIVATE
  -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignore.txt)
target_link_libraries(vcrf_fuzz_readers
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json assimp::assimp ${VCRF_OCCT_TOOLKITS} vcrf_warnings)
vcrf_precompile(vcrf_fuzz_readers)

# vcrf_add_fuzzer(NAME SOURCE [DEFINITION d] [LIBRARIES l...]): the executable fuzz_NAME.
function(vcrf_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "DEFINITION" "LIBRARIES" ${ARGN})
  add_executable(fuzz_${name} ${source})
  if(ARG_DEFINITION)
    target_compile_definitions(fuzz_${name} PRIVATE ${ARG_DEFINITION})
  endif()
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${VCRF_FUZZ_SANITIZERS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${VCRF_FUZZ_SANITIZERS})
  target_link_libraries(fuzz_${name} PRIVATE vcrf_fuzz_readers ${ARG_LIBRARIES} vcrf_warnings)
endfunction()

vcrf_add_fuzzer(surface_json fuzz_surface_json.cpp)
vcrf_add_fuzzer(toolpath fuzz_toolpath.cpp)
vcrf_add_fuzzer(machine fuzz_machine.cpp)
vcrf_add_fuzzer(sweep_grid fuzz_sweep_grid.cpp)
foreach(format ply off stl obj)
  vcrf_add_fuzzer(mesh_${format} fuzz_mesh_import.cpp DEFINITION VCRF_FUZZ_MESH_EXTENSION=".${format}"
    LIBRARIES assimp::assimp)
endforeach()
foreach(format step iges)
  vcrf_add_fuzzer(cad_${format} fuzz_cad_import.cpp DEFINITION VCRF_FUZZ_CAD_EXTENSION=".${format}"
    LIBRARIES ${VCRF_OCCT_TOOLKITS})
endforeach()
