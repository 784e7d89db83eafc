# What users do with runs: labelled datasets (formats, manifest, shards and
# merge, resume), the leader paper's databases and tables, the process pool.
uavtb_add_test(datagen_test SOURCES datagen/datagen_test.cc
  LIBS uavtb_workflows uavtb_test_support opencv_imgcodecs nlohmann_json::nlohmann_json
  LABELS scenario)
# leader-db and eval-leader on a reduced grid (docs/leader.md).
uavtb_add_test(leader_paper_test SOURCES leader_paper/leader_paper_test.cc
  LIBS uavtb_workflows uavtb_test_support opencv_imgcodecs opencv_imgproc
       nlohmann_json::nlohmann_json
  LABELS scenario)
target_compile_definitions(leader_paper_test PRIVATE UAVTB_CLI="$<TARGET_FILE:uavtb>")
add_dependencies(leader_paper_test uavtb)
uavtb_add_test(workflows_common_test SOURCES common/process_pool_test.cc common/json_file_test.cc
  LIBS uavtb_workflows LABELS unit)
# Sweep specs, the grid and the breakdown rule.
uavtb_add_test(sweep_test SOURCES sweep/sweep_test.cc LIBS uavtb_workflows LABELS unit)
