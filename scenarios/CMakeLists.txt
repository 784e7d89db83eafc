# The run engine: scenario files in, a closed-loop run and its outputs out
# (docs/design.md, Layout). config/ reads and validates, build/ makes the run's
# world and stages, run/ schedules them, output/ writes plots, video, PNG.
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
  src/build/builder.cc
  src/build/dm642_latency.cc
  src/build/leader_tables.cc
  src/build/stage_registry.cc
  src/config/chain_file.cc
  src/config/injector_registry.cc
  src/config/loader.cc
  src/config/loader_airframe.cc
  src/config/loader_cameras.cc
  src/config/loader_controllers.cc
  src/config/loader_environment.cc
  src/config/loader_perception.cc
  src/config/loader_vehicles.cc
  src/config/overrides.cc
  src/config/yaml_reader.cc
  src/output/injection_records.cc
  src/output/plot.cc
  src/output/png.cc
  src/output/progress_bar.cc
  src/output/run_plots.cc
  src/output/video.cc
  src/run/bus.cc
  src/run/camera_stages.cc
  src/run/control_stages.cc
  src/run/landing_stages.cc
  src/run/metrics.cc
  src/run/probe.cc
  src/run/record_stage.cc
  src/run/recorder.cc
  src/run/report_json.cc
  src/run/runner.cc
  src/run/scheduler.cc
  src/run/vehicle_stages.cc)
target_include_directories(uavtb_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(uavtb_scenarios PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}"
                                           UAVTB_VERSION="${PROJECT_VERSION}")
target_link_libraries(uavtb_scenarios
  PUBLIC uavtb_control uavtb_render uavtb_sim yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE uavtb_dm642_host PkgConfig::PNG opencv_imgproc opencv_imgcodecs opencv_videoio
          uavtb_warnings)
