# The run engine: scenario files (config/), the closed loop (run/), its
# outputs (output/).
uavtb_add_test(scenario_loader_test
  SOURCES config/loader_test.cc config/loader_errors_test.cc config/loader_cameras_test.cc
          config/loader_navigation_test.cc config/overrides_test.cc
  LIBS uavtb_scenarios LABELS unit)
uavtb_add_test(scheduler_test SOURCES run/scheduler_test.cc LIBS uavtb_scenarios LABELS unit)
uavtb_add_test(scenario_run_test SOURCES run/run_test.cc LIBS uavtb_scenarios LABELS scenario)
# Landing-spot selection and the landing controller in the closed loop.
uavtb_add_test(landing_run_test SOURCES run/landing_run_test.cc LIBS uavtb_scenarios
  LABELS scenario)
uavtb_add_test(metrics_test SOURCES run/metrics_test.cc LIBS uavtb_scenarios LABELS unit)
uavtb_add_test(png_test SOURCES output/png_test.cc output/plot_test.cc
  LIBS uavtb_scenarios opencv_imgcodecs opencv_imgproc LABELS unit)
# The leader_moments pipeline in the closed loop: its keys, the shipped
# topology, formation from the camera against the radio alone, and the turn
# detection metric.
uavtb_add_test(leader_loop_test
  SOURCES run/leader_loop_test.cc run/leader_loop_run_test.cc run/turn_metric_test.cc
  LIBS uavtb_scenarios opencv_imgproc LABELS scenario)
# The fast scenarios (tag `fast`) through `uavtb regress`: every seed must
# pass its expectations. Slow ones (tag `slow`) are left to scenario_run_test
# and to full regression runs.
add_test(NAME regress_fast
  COMMAND uavtb regress ${UAVTB_SOURCE_DIR}/scenarios --tag fast --no-video -j 2
          --out ${CMAKE_BINARY_DIR}/regress_fast)
set_tests_properties(regress_fast PROPERTIES LABELS scenario)
# The robustness guard: both leader pipelines through the camera defects they
# hold (examples/sweeps/robustness_fast.yaml, a sweep spec run as regression
# runs). The full acceptance is `uavtb regress examples/sweeps --tag
# robustness` (docs/regress.md).
add_test(NAME regress_robustness_fast
  COMMAND uavtb regress ${UAVTB_SOURCE_DIR}/examples/sweeps/robustness_fast.yaml --no-video -j 2
          --out ${CMAKE_BINARY_DIR}/regress_robustness_fast)
set_tests_properties(regress_robustness_fast PROPERTIES LABELS scenario)
