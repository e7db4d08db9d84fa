# Benchmarks: programs that print figures (never timed tests).
foreach(area physics optimal planner render audio fly logbook sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
