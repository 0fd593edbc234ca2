add_executable(vcrf
  vcrf/main.cpp
  vcrf/cli_plan.cpp
  vcrf/cli_verify.cpp
  vcrf/cli_common.cpp)
target_include_directories(vcrf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vcrf PRIVATE vcrf::core Boost::program_options vcrf_warnings)
