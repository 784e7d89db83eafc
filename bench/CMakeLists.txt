# Google Benchmark programs (speed is measured here, never asserted in tests).
add_executable(bench_render bench_render.cc)
target_link_libraries(bench_render PRIVATE uavtb_render uavtb_test_support benchmark::benchmark uavtb_warnings)
target_compile_definitions(bench_render PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

add_executable(bench_perception bench_perception.cc)
target_link_libraries(bench_perception PRIVATE uavtb_perception benchmark::benchmark uavtb_warnings)
target_compile_definitions(bench_perception PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

add_executable(bench_inject bench_inject.cc bench_inject_photometric.cc bench_inject_sensor.cc)
target_link_libraries(bench_inject PRIVATE uavtb_render benchmark::benchmark uavtb_warnings)
target_compile_definitions(bench_inject PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

add_executable(bench_subframes bench_subframes.cc)
target_link_libraries(bench_subframes PRIVATE uavtb_render uavtb_test_support benchmark::benchmark uavtb_warnings)
target_compile_definitions(bench_subframes PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

add_executable(bench_moments bench_moments.cc)
target_link_libraries(bench_moments PRIVATE uavtb_perception benchmark::benchmark uavtb_warnings)
target_compile_definitions(bench_moments PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

add_executable(bench_stabilize bench_stabilize.cc)
target_link_libraries(bench_stabilize PRIVATE uavtb_perception opencv_imgproc benchmark::benchmark
                                      uavtb_warnings)
target_compile_definitions(bench_stabilize PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

add_executable(bench_leader bench_leader.cc)
target_link_libraries(bench_leader PRIVATE uavtb_perception opencv_imgproc benchmark::benchmark
                                   uavtb_warnings)
target_compile_definitions(bench_leader PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

add_executable(bench_datagen bench_datagen.cc)
target_link_libraries(bench_datagen PRIVATE uavtb_workflows benchmark::benchmark uavtb_warnings)
target_compile_definitions(bench_datagen PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

# The leader_moments pipeline per 640 x 480 frame, with per-stage times, on
# the pipeline tests' synthetic scene.
add_executable(bench_leader_pipeline bench_leader_pipeline.cc)
target_link_libraries(bench_leader_pipeline PRIVATE uavtb_perception uavtb_dm642_host opencv_imgproc
                                            uavtb_test_support benchmark::benchmark uavtb_warnings)
target_compile_definitions(bench_leader_pipeline PRIVATE UAVTB_SOURCE_DIR="${UAVTB_SOURCE_DIR}")

# The DM642 fixed-point kernels (emulated) beside their float/OpenCV twins,
# per 640 x 480 frame.
add_executable(bench_dm642 bench_dm642.cc)
target_link_libraries(bench_dm642 PRIVATE uavtb_dm642 uavtb_dm642_host uavtb_perception
                                  opencv_imgproc benchmark::benchmark uavtb_warnings)

add_executable(bench_landing bench_landing.cc)
target_link_libraries(bench_landing PRIVATE uavtb_perception opencv_imgproc uavtb_test_support
                                    benchmark::benchmark uavtb_warnings)
