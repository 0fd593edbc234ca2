add_executable(vcrf
  vcrf/main.cpp
  vcrf/cli_plan.cpp
  vcrf/cli_verify.cpp
  vcrf/cli_tessellate.cpp
  vcrf/cli_compare.cpp
  vcrf/cli_export.cpp
  vcrf/cli_plot.cpp
  vcrf/python_script.cpp
  vcrf/cli_sweep.cpp
  vcrf/cli_sweep_merge.cpp
  vcrf/sweep_run.cpp
  vcrf/cli_common.cpp
  vcrf/plan_args.cpp
  vcrf/progress_display.cpp
  vcrf/cli_bench.cpp
  vcrf/bench_workloads.cpp
  vcrf/cli_baselines.cpp
  vcrf/baseline_rows.cpp
  vcrf/cli_post.cpp
  vcrf/post_args.cpp)
target_include_directories(vcrf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vcrf PRIVATE vcrf::core Boost::program_options nlohmann_json::nlohmann_json vcrf_warnings)
vcrf_precompile(vcrf <boost/program_options.hpp>)
# The plotting script vcrf plot runs, copied beside the binary (re-copied whenever it changes).
configure_file(vcrf/vcrf_plot.py ${CMAKE_CURRENT_BINARY_DIR}/vcrf_plot.py COPYONLY)
