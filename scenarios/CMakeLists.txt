# The default scenario is compiled in so `uavtb run` works with no file.
set(UAVTB_DEFAULT_SCENARIO ${CMAKE_CURRENT_SOURCE_DIR}/leader_follower.yaml)
set(UAVTB_DEFAULT_SCENARIO_CC ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cc)
add_custom_command(
  OUTPUT ${UAVTB_DEFAULT_SCENARIO_CC}
  COMMAND ${CMAKE_COMMAND} -DIN=${UAVTB_DEFAULT_SCENARIO} -DOUT=${UAVTB_DEFAULT_SCENARIO_CC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${UAVTB_DEFAULT_SCENARIO} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake)

add_library(uavtb_scenarios
  ${UAVTB_DEFAULT_SCENARIO_CC}
  src/chain_file.cc
  src/coco_eval.cc
  src/datagen.cc
  src/datagen_dataset.cc
  src/datagen_sequence.cc
  src/datagen_spec.cc
  src/png_encode.cc
  src/gallery.cc
  src/leader_db.cc
  src/leader_db_foreground.cc
  src/leader_db_io.cc
  src/leader_eval.cc
  src/leader_eval_chart.cc
  src/leader_eval_query.cc
  src/leader_eval_tables.cc
  src/injector_registry.cc
  src/loader.cc
  src/loader_airframe.cc
  src/loader_cameras.cc
  src/loader_controllers.cc
  src/loader_environment.cc
  src/loader_perception.cc
  src/yaml_reader.cc
  src/builder.cc
  src/builder_leader_table.cc
  src/dm642_latency.cc
  src/scheduler.cc
  src/runner.cc
  src/runner_link.cc
  src/recorder.cc
  src/regress.cc
  src/metrics.cc
  src/report.cc
  src/plot.cc
  src/run_plots.cc
  src/tune.cc
  src/tune_outputs.cc
  src/tune_spec.cc
  src/tune_batch.cc
  src/video.cc)
target_include_directories(uavtb_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(uavtb_scenarios PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}"
                                           UAVTB_VERSION="${PROJECT_VERSION}")
target_link_libraries(uavtb_scenarios
  PUBLIC uavtb_control uavtb_render uavtb_sim
  PRIVATE uavtb_dm642_host yaml-cpp nlohmann_json::nlohmann_json PkgConfig::NLOPT PkgConfig::PNG opencv_imgproc opencv_imgcodecs opencv_videoio
          uavtb_warnings)
