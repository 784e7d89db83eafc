# Helpers shared by the tests and benches: a World with its Renderer, tiny
# MJCF models and the MuJoCo-warning fixture, synthetic perception scenes and
# leader silhouettes, the CLI runner and file trees. Included as
# "support/<file>.h".
add_library(uavtb_test_support STATIC
  flight_scenario.cc
  leader_shapes.cc
  synthetic_scene.cc
  world_renderer.cc)
target_include_directories(uavtb_test_support PUBLIC ${UAVTB_SOURCE_DIR}/tests)
target_compile_definitions(uavtb_test_support PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")
target_link_libraries(uavtb_test_support PUBLIC uavtb_render uavtb_perception GTest::gtest
                                         PRIVATE opencv_imgproc uavtb_warnings)
