# cmake -P script: README.md quotes tests/install/consumer/CMakeLists.txt and main.cpp verbatim,
# each as a fenced block, so the consumer the install test builds is the one the README shows.
file(READ ${README} readme)
foreach(pair "cmake;CMakeLists.txt" "cpp;main.cpp")
  list(GET pair 0 language)
  list(GET pair 1 name)
  file(READ ${CONSUMER_DIR}/${name} text)
  string(FIND "${readme}" "```${language}\n${text}```\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${README} does not quote ${CONSUMER_DIR}/${name} verbatim in a ```${language} block")
  endif()
endforeach()
