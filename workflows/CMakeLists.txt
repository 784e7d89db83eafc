# What users do with runs (docs/design.md, Layout): regress, sweep, datagen, tune,
# the leader paper's databases and tables, the inject and gallery tools, and
# the one process pool they share.
add_library(uavtb_workflows
  src/common/json_file.cc
  src/common/markup.cc
  src/common/process_pool.cc
  src/common/run_child.cc
  src/datagen/datagen.cc
  src/datagen/dataset.cc
  src/datagen/draws.cc
  src/datagen/samplers.cc
  src/datagen/sequence.cc
  src/datagen/spec.cc
  src/leader_paper/databases.cc
  src/leader_paper/databases_io.cc
  src/leader_paper/eval.cc
  src/leader_paper/eval_chart.cc
  src/leader_paper/eval_query.cc
  src/leader_paper/eval_tables.cc
  src/regress/baseline.cc
  src/regress/regress.cc
  src/regress/reports.cc
  src/sweep/outputs.cc
  src/sweep/spec.cc
  src/sweep/sweep.cc
  src/tools/gallery.cc
  src/tools/inject.cc
  src/tune/batch.cc
  src/tune/outputs.cc
  src/tune/spec.cc
  src/tune/tune.cc)
target_include_directories(uavtb_workflows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(uavtb_workflows PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}"
                                           UAVTB_VERSION="${PROJECT_VERSION}")
target_link_libraries(uavtb_workflows
  PUBLIC uavtb_scenarios
  PRIVATE uavtb_dm642_host PkgConfig::NLOPT opencv_imgproc opencv_imgcodecs uavtb_warnings)
