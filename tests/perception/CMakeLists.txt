uavtb_add_test(perception_test
  SOURCES synthetic_scene.cc flight_scenario.cc color_blob_detector_test.cc
          leader_tracker_test.cc range_bias_test.cc pipeline_test.cc
  LIBS uavtb_perception opencv_imgproc
  LABELS unit)
# Image moments: raw/central, Hu, complex radial and Zernike invariants.
uavtb_add_test(moments_test SOURCES moments_test.cc LIBS uavtb_perception opencv_imgproc LABELS unit)
# Ego-motion stabiliser and background subtraction.
uavtb_add_test(stabilize_test SOURCES stabilize_test.cc bgsub_test.cc
  LIBS uavtb_perception opencv_imgproc LABELS unit)
# Tracking metrics (CLEAR-MOT, identity metrics) against MOTChallenge data
# with published values (tests/data/mot).
uavtb_add_test(mot_metrics_test SOURCES mot_metrics_test.cc LIBS uavtb_perception LABELS unit)
target_include_directories(mot_metrics_test PRIVATE ${UAVTB_SOURCE_DIR}/perception/src)
# Leader identification (moment vectors, SIFT/ASIFT), mean shift tracking and
# the pose look-up table, on synthetic silhouettes and textures.
uavtb_add_test(leader_test
  SOURCES leader_shapes.cc moment_identifier_test.cc feature_identifier_test.cc
          mean_shift_tracker_test.cc pose_table_test.cc
  LIBS uavtb_perception opencv_imgproc
  LABELS unit)
# The leader_moments pipeline (stabilise, background subtraction, blob,
# identification, mean shift, pose look-up) on synthetic panning frames.
uavtb_add_test(leader_moments_test SOURCES leader_moments_pipeline_test.cc
  LIBS uavtb_perception opencv_imgproc LABELS unit)
target_include_directories(leader_moments_test PRIVATE ${UAVTB_SOURCE_DIR}/perception/src)
# DM642 fixed-point kernels: the C64x emulation on hand-worked vectors; the
# kernels against their float references and against golden vectors
# (tests/data/dm642); and the check that a float in a kernel object fails
# the build (-mgeneral-regs-only); the DM642 timing model on hand-worked cases.
uavtb_add_test(dm642_test
  SOURCES dm642_intrinsics_test.cc dm642_kernels_test.cc dm642_moments_test.cc dm642_golden_test.cc
          dm642_leader_kernels_test.cc
          dm642_zernike_test.cc dm642_mean_shift_test.cc dm642_timing_test.cc leader_shapes.cc
  LIBS uavtb_dm642 uavtb_dm642_host uavtb_perception opencv_imgproc LABELS unit)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  # Compiles a float-using file with the kernel library's own options: passes
  # only on the compiler's float diagnostic, so it fails if the option is
  # dropped from uavtb_dm642 (or the file fails for any other reason).
  add_test(NAME dm642_float_use_fails_build
           COMMAND ${CMAKE_C_COMPILER} "$<TARGET_PROPERTY:uavtb_dm642,COMPILE_OPTIONS>" -c
                   ${UAVTB_SOURCE_DIR}/tests/data/dm642/uses_float.c -o uses_float.o
           COMMAND_EXPAND_LISTS)
  set_tests_properties(dm642_float_use_fails_build PROPERTIES
                       PASS_REGULAR_EXPRESSION "with SSE disabled" LABELS unit)
endif()
