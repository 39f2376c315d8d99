# Fuzz targets (test/fuzz/): the BVH parser, the rig-file loader, the fusion's parameter file
# loader and the message conversions, each a LLVMFuzzerTestOneInput. Included by CMakeLists.txt
# within CATKIN_ENABLE_TESTING.
#   Normal build: each links replay_main.cpp, and the test fuzz_replay_<target> runs it once on
#     every seed (corpus/<target>/) and every kept crash input (regressions/<target>/).
#   -DSKELETON_FUSION_LIBFUZZER=ON (clang, the sanitizer workspace of scripts/test --sanitize):
#     each links libFuzzer; fuzz_replay_<target> replays the same files (-runs=0), and
#     fuzz_<target> fuzzes for SKELETON_FUSION_FUZZ_RUNS inputs (at most 30 s) from the seeds (seed 1, so a
#     run is repeatable), writing any crash input straight into regressions/<target>/, where
#     the normal suite replays it from then on.
option(SKELETON_FUSION_LIBFUZZER "build the fuzz targets with libFuzzer (clang)" OFF)
set(SKELETON_FUSION_FUZZ_RUNS 20000 CACHE STRING "inputs each fuzz_<target> test runs")
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz)
set(fuzz_link_bvh skeleton_fusion_sim)
set(fuzz_link_rig_config skeleton_fusion_sim)
set(fuzz_link_fusion_params skeleton_fusion_params_file)
set(fuzz_link_conversions skeleton_fusion_ros_common)
foreach(fuzz_target bvh rig_config fusion_params conversions)
  set(fuzz_executable fuzz_${fuzz_target})
  if(SKELETON_FUSION_LIBFUZZER)
    add_executable(${fuzz_executable} EXCLUDE_FROM_ALL test/fuzz/${fuzz_executable}.cpp)
    target_link_libraries(${fuzz_executable} -fsanitize=fuzzer)  # libFuzzer's main
    set(fuzz_replay_flags -runs=0)
  else()
    add_executable(${fuzz_executable} EXCLUDE_FROM_ALL test/fuzz/${fuzz_executable}.cpp
      test/fuzz/replay_main.cpp)
    set(fuzz_replay_flags)
  endif()
  target_link_libraries(${fuzz_executable} ${fuzz_link_${fuzz_target}})
  add_dependencies(tests ${fuzz_executable})
  add_test(NAME fuzz_replay_${fuzz_target} COMMAND ${fuzz_executable} ${fuzz_replay_flags}
    ${fuzz_dir}/corpus/${fuzz_target} ${fuzz_dir}/regressions/${fuzz_target})
  if(SKELETON_FUSION_LIBFUZZER)
    # The corpus grows in the build folder; the seeds and the regressions stay as checked in.
    set(fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus/${fuzz_target})
    file(MAKE_DIRECTORY ${fuzz_work})
    add_test(NAME fuzz_${fuzz_target} COMMAND ${fuzz_executable} -runs=${SKELETON_FUSION_FUZZ_RUNS}
      -max_total_time=30 -seed=1 -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
      -artifact_prefix=${fuzz_dir}/regressions/${fuzz_target}/
      ${fuzz_work} ${fuzz_dir}/corpus/${fuzz_target} ${fuzz_dir}/regressions/${fuzz_target})
    set_tests_properties(fuzz_${fuzz_target} PROPERTIES LABELS fuzz)
  endif()
endforeach()
