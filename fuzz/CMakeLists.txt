# libFuzzer target over the script language (configure with clang and -DCTL_BUILD_FUZZ=ON; every
# library is then built with AddressSanitizer, and ctl_lang with the fuzzer's coverage instrumentation).
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCTL_BUILD_FUZZ=ON -DCTL_BUILD_TESTS=OFF
#   cmake --build build-fuzz --target fuzz_interpreter
#   build-fuzz/fuzz/fuzz_interpreter -max_total_time=60 build-fuzz/corpus fuzz/corpus
add_executable(fuzz_interpreter fuzz_interpreter.cpp)
target_link_libraries(fuzz_interpreter PRIVATE ctl_lang)
target_compile_options(fuzz_interpreter PRIVATE -fsanitize=fuzzer,address)
target_link_options(fuzz_interpreter PRIVATE -fsanitize=fuzzer,address)
