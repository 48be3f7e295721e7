# One Catch2 executable per module (tests/<module>/*.cpp), each test case
# registered with CTest. Tests find their fixtures through SABO_SOURCE_DIR and
# the pipeline executable through SABO_PIPELINE_EXE.
find_package(Catch2 REQUIRED)
include(Catch)

add_library(sabo_test_main STATIC catch_main.cpp)
target_link_libraries(sabo_test_main PUBLIC Catch2::Catch2)
target_compile_definitions(sabo_test_main PUBLIC
  SABO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SABO_PIPELINE_EXE="$<TARGET_FILE:pipeline>")
target_include_directories(sabo_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

foreach(module terrain mesh solver pipeline)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(srcs)
    add_executable(test_${module} ${srcs})
    target_link_libraries(test_${module} PRIVATE sabo_test_main sabo::${module} sabo_warnings)
    if(module STREQUAL "pipeline")
      add_dependencies(test_${module} pipeline)  # end-to-end tests run the executable
    endif()
    # Passive OpenMP waits: ctest runs tests side by side, and spinning barrier threads
    # of one test starve the others (pipeline/main.cpp sleepAtOpenMpBarriers).
    # --warn NoTests: a name ctest cannot pass through (it splits at ";") must fail, not
    # pass as "No test cases matched".
    catch_discover_tests(test_${module} TEST_PREFIX "${module}: " EXTRA_ARGS --warn NoTests
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
  endif()
endforeach()

if(SABO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# docs/case-file.md must be what `pipeline schema` prints now (CheckCaseFileDoc.cmake).
add_test(NAME docs_case_file_current
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:pipeline> -DDOC=${PROJECT_SOURCE_DIR}/docs/case-file.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckCaseFileDoc.cmake)
