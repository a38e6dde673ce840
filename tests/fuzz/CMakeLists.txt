# libFuzzer targets, one per parser the project owns. Built only with
# -DAEROWRENCH_BUILD_FUZZERS=ON (the top-level option) and clang; scripts/fuzz configures,
# builds and runs them.
# For coverage inside the parsers, configure the whole build with
#   -DAEROWRENCH_SANITIZE=ON -DCMAKE_C_FLAGS=-fsanitize=fuzzer-no-link -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AEROWRENCH_BUILD_FUZZERS needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "the parsers are not built with -fsanitize=fuzzer-no-link: coverage only in the harnesses")
endif()

set(aw_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_custom_target(aerowrench_fuzzers)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/known_failures.txt aw_known_failures REGEX "^fuzz_")
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seed_sources.txt aw_seed_sources REGEX "^fuzz_")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/known_failures.txt ${CMAKE_CURRENT_SOURCE_DIR}/seed_sources.txt)

# aw_add_fuzzer(NAME SOURCE... LIBS lib...): one libFuzzer executable.
function(aw_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_compile_options(${name} PRIVATE ${aw_fuzz_flags})
  target_link_options(${name} PRIVATE ${aw_fuzz_flags})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  add_dependencies(aerowrench_fuzzers ${name})
  # Regression test: every seed (corpus/<name>/ and seed_sources.txt) and former crash input
  # runs once, known failures excepted.
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  foreach(line ${aw_seed_sources})
    if(line MATCHES "^${name} +([^ ]+)$")
      file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_1})
      list(APPEND inputs ${sources})
    endif()
  endforeach()
  foreach(line ${aw_known_failures})
    string(REGEX MATCH "^${name} ([^ ]+)" known ${line})
    if(known)
      list(REMOVE_ITEM inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/${CMAKE_MATCH_1})
    endif()
  endforeach()
  add_test(NAME fuzz.${name}.corpus COMMAND ${name} -timeout=10 ${inputs})
endfunction()

aw_add_fuzzer(fuzz_design_json fuzz_design_json.cpp LIBS aerowrench::design_model)
aw_add_fuzzer(fuzz_design_config fuzz_design_config.cpp LIBS aerowrench::optimise)
aw_add_fuzzer(fuzz_model_description fuzz_model_description.cpp LIBS aerowrench_cosim)
aw_add_fuzzer(fuzz_ssd fuzz_ssd.cpp LIBS aerowrench_cosim)
aw_add_fuzzer(fuzz_ssp_file fuzz_ssp_file.cpp LIBS aerowrench_cosim)
aw_add_fuzzer(fuzz_lcm_log fuzz_lcm_log.cpp LIBS aerowrench_cosim)
aw_add_fuzzer(fuzz_command_line fuzz_command_line.cpp LIBS aerowrench_cosim)
