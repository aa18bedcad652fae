# libFuzzer target of the dictionary parser: -DSPH_BUILD_FUZZER=ON with clang.
# The dictionary sources are compiled into the fuzzer so they carry coverage
# instrumentation and the sanitizers. ctest runs it for 30 s over a copy of
# the seed corpus (libFuzzer adds the inputs it finds to that copy), with
# the syntax's tokens as its mutation dictionary.
if(SPH_BUILD_FUZZER AND CMAKE_CXX_COMPILER_ID MATCHES Clang)
  get_target_property(dictionarySources sphDictionary SOURCES)
  get_target_property(dictionaryDir sphDictionary SOURCE_DIR)
  list(TRANSFORM dictionarySources PREPEND ${dictionaryDir}/)
  set(fuzzFlags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
  add_executable(dictionaryFuzzer dictionaryFuzzer.cpp ${dictionarySources})
  target_compile_options(dictionaryFuzzer PRIVATE ${fuzzFlags})
  target_link_options(dictionaryFuzzer PRIVATE ${fuzzFlags})
  target_link_libraries(dictionaryFuzzer PRIVATE sphCore)
  add_test(NAME dictionaryFuzzer
    COMMAND sh -c "rm -rf corpus && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/corpus' corpus && \
'$<TARGET_FILE:dictionaryFuzzer>' -max_total_time=30 -dict='${CMAKE_CURRENT_SOURCE_DIR}/dictionaryFuzzer.dict' -max_len=4096 -rss_limit_mb=2048 -timeout=10 corpus"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(dictionaryFuzzer PROPERTIES LABELS unit TIMEOUT 400)
endif()
