# Loader/validator tests (scenario_loader_test) and runner/scenario tests.
uavtb_add_test(scenario_loader_test SOURCES loader_test.cc LIBS uavtb_scenarios LABELS unit)
uavtb_add_test(scheduler_test SOURCES scheduler_test.cc LIBS uavtb_scenarios LABELS unit)
uavtb_add_test(scenario_run_test SOURCES run_test.cc LIBS uavtb_scenarios LABELS scenario)
uavtb_add_test(cli_test SOURCES cli_test.cc cli_tools_test.cc cli_regress_test.cc cli_tune_test.cc
          cli_datagen_test.cc
  LIBS uavtb_core opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(cli_test PRIVATE UAVTB_CLI="$<TARGET_FILE:uavtb>")
add_dependencies(cli_test uavtb)
uavtb_add_test(metrics_test SOURCES metrics_test.cc LIBS uavtb_scenarios LABELS unit)
target_include_directories(metrics_test PRIVATE ${CMAKE_SOURCE_DIR}/scenarios/src)
# The fast scenarios (tag `fast`) through `uavtb regress`: every seed must
# pass its expectations. Slow ones (tag `slow`) are left to scenario_run_test
# and to full regression runs.
add_test(NAME regress_fast
  COMMAND uavtb regress ${UAVTB_SOURCE_DIR}/scenarios --tag fast --no-video -j 2
          --out ${CMAKE_BINARY_DIR}/regress_fast)
set_tests_properties(regress_fast PROPERTIES LABELS scenario)
# Labelled datasets: formats, manifest, shards and merge, resume.
uavtb_add_test(datagen_test SOURCES datagen_test.cc png_encode_test.cc
  LIBS uavtb_scenarios opencv_imgcodecs nlohmann_json::nlohmann_json LABELS scenario)
target_include_directories(datagen_test PRIVATE ${CMAKE_SOURCE_DIR}/scenarios/src)
# COCO detection metrics (uavtb eval --format coco).
uavtb_add_test(coco_eval_test SOURCES coco_eval_test.cc LIBS uavtb_scenarios LABELS unit)
# leader-db and eval-leader on a reduced grid (docs/leader.md).
uavtb_add_test(leader_db_test SOURCES leader_db_test.cc
  LIBS uavtb_scenarios opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json LABELS scenario)
target_compile_definitions(leader_db_test PRIVATE UAVTB_CLI="$<TARGET_FILE:uavtb>")
add_dependencies(leader_db_test uavtb)
# The leader_moments pipeline in the closed loop: its keys, the shipped
# topology, formation from the camera against the radio alone, and the turn
# detection metric.
uavtb_add_test(leader_loop_test SOURCES leader_loop_test.cc leader_loop_run_test.cc turn_metric_test.cc
  LIBS uavtb_scenarios opencv_imgproc LABELS scenario)
target_include_directories(leader_loop_test PRIVATE ${CMAKE_SOURCE_DIR}/scenarios/src)
