foreach(part fmi2 interface master drone standalone systems bench stress conformance)
  add_subdirectory(${part})
endforeach()
