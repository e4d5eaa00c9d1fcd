# libFuzzer targets (clang only; `make fuzz` configures build-fuzz with clang and the sanitizers
# and runs each). Their regression inputs, tests/fuzz/regressions/<target>/, replay in every
# build through fuzz_regressions_test.cc.
foreach(target scene grasps_json grasps_csv grasps_npy mesh)
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_link_libraries(${target}_fuzzer PRIVATE placegrasp_core)
  target_compile_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
