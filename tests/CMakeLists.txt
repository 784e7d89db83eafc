include(GoogleTest)

# uavtb_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary, tests discovered by CTest.
function(uavtb_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main uavtb_warnings)
  target_compile_definitions(${name} PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(scenarios)
add_subdirectory(slurm)
