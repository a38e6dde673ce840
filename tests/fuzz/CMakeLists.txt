# libFuzzer targets, one per parser the project owns (issue 8). Built only with
# -DAEROWRENCH_BUILD_FUZZERS=ON and clang; scripts/fuzz configures, builds and runs them.
# For coverage inside the parsers, configure the whole build with
#   -DAEROWRENCH_SANITIZE=ON -DCMAKE_C_FLAGS=-fsanitize=fuzzer-no-link -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link
option(AEROWRENCH_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(NOT AEROWRENCH_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AEROWRENCH_BUILD_FUZZERS needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "the parsers are not built with -fsanitize=fuzzer-no-link: coverage only in the harnesses")
endif()

set(aw_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(AEROWRENCH_FUZZ_TARGETS "" CACHE INTERNAL "the libFuzzer targets")
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/known_failures.txt aw_known_failures REGEX "^fuzz_")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/known_failures.txt)

# aw_add_fuzzer(NAME SOURCE... LIBS lib...): one libFuzzer executable.
function(aw_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_compile_options(${name} PRIVATE ${aw_fuzz_flags})
  target_link_options(${name} PRIVATE ${aw_fuzz_flags})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  set(AEROWRENCH_FUZZ_TARGETS ${AEROWRENCH_FUZZ_TARGETS} ${name} CACHE INTERNAL "the libFuzzer targets")
  # Regression test: every seed and former crash input runs once, known failures excepted.
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  foreach(line ${aw_known_failures})
    string(REGEX MATCH "^${name} ([^ ]+)" known ${line})
    if(known)
      list(REMOVE_ITEM inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/${CMAKE_MATCH_1})
    endif()
  endforeach()
  add_test(NAME fuzz.${name}.corpus COMMAND ${name} -timeout=10 ${inputs})
endfunction()

aw_add_fuzzer(fuzz_design_json fuzz_design_json.cpp LIBS aerowrench::design_model)

if(TARGET aerowrench_optimise)
  aw_add_fuzzer(fuzz_design_config fuzz_design_config.cpp LIBS aerowrench::optimise)
endif()

if(TARGET aerowrench_cosim)
  aw_add_fuzzer(fuzz_model_description fuzz_model_description.cpp LIBS aerowrench_cosim)
  aw_add_fuzzer(fuzz_ssd fuzz_ssd.cpp LIBS aerowrench_cosim)
  aw_add_fuzzer(fuzz_ssp_file fuzz_ssp_file.cpp LIBS aerowrench_cosim)
  aw_add_fuzzer(fuzz_lcm_log fuzz_lcm_log.cpp LIBS aerowrench_cosim)
endif()

add_custom_target(aerowrench_fuzzers DEPENDS ${AEROWRENCH_FUZZ_TARGETS})
