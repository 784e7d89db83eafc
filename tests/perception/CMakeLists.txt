uavtb_add_test(perception_test
  SOURCES detect/color_blob_detector_test.cc detect/figure_ground_test.cc segment/noise_test.cc
          track/leader_tracker_test.cc
          pipeline/range_bias_test.cc pipeline/color_blob_pipeline_test.cc
  LIBS uavtb_perception uavtb_test_support opencv_imgproc
  LABELS unit)
# Image moments: raw/central, Hu, complex radial and Zernike invariants.
uavtb_add_test(moments_test
  SOURCES moments/moments_test.cc moments/hu_test.cc moments/tilt_test.cc moments/radial_test.cc
          moments/zernike_test.cc
  LIBS uavtb_perception uavtb_test_support opencv_imgproc
  LABELS unit)
# Ego-motion stabiliser and background subtraction.
uavtb_add_test(stabilize_test SOURCES stabilize/stabilize_test.cc stabilize/homography_test.cc
          bgsub/bgsub_test.cc
  LIBS uavtb_perception uavtb_test_support opencv_imgproc LABELS unit)
# The landing-spot pipeline's parts: running-Gaussian background, evidence,
# Potts min cut, free-space distance map and spot, and the chain end to end.
uavtb_add_test(landing_test SOURCES landing/landing_test.cc
  LIBS uavtb_perception uavtb_test_support opencv_imgproc LABELS unit)
# Tracking metrics (CLEAR-MOT, identity metrics) against MOTChallenge data
# with published values (tests/data/mot).
uavtb_add_test(mot_metrics_test SOURCES metrics/mot_metrics_test.cc LIBS uavtb_perception LABELS unit)
# COCO detection metrics (uavtb eval --format coco).
uavtb_add_test(coco_eval_test SOURCES metrics/coco_eval_test.cc LIBS uavtb_perception LABELS unit)
# Leader identification (moment vectors, SIFT/ASIFT, their fusion), mean
# shift tracking, the pose look-up table and the visible-part match, on
# synthetic silhouettes and textures.
uavtb_add_test(leader_test
  SOURCES identify/moment_identifier_test.cc identify/feature_identifier_test.cc
          identify/fused_identification_test.cc
          track/mean_shift_tracker_test.cc pose/pose_table_test.cc pose/silhouette_match_test.cc
  LIBS uavtb_perception uavtb_test_support opencv_imgproc
  LABELS unit)
# The leader_moments pipeline (stabilise, background subtraction, blob,
# identification, mean shift, pose look-up) on synthetic panning frames.
uavtb_add_test(leader_moments_test SOURCES pipeline/leader_moments_pipeline_test.cc
  LIBS uavtb_perception uavtb_test_support opencv_imgproc LABELS unit)
# DM642 fixed-point kernels: the C64x emulation on hand-worked vectors; the
# kernels against their float references and against golden vectors
# (tests/data/dm642); and the check that a float in a kernel object fails
# the build (-mgeneral-regs-only); the DM642 timing model on hand-worked cases.
uavtb_add_test(dm642_test
  SOURCES dm642/dm642_intrinsics_test.cc dm642/dm642_kernels_test.cc dm642/dm642_moments_test.cc
          dm642/dm642_golden_test.cc dm642/dm642_leader_kernels_test.cc dm642/dm642_zernike_test.cc
          dm642/dm642_mean_shift_test.cc dm642/dm642_timing_test.cc
  LIBS uavtb_dm642 uavtb_dm642_host uavtb_perception uavtb_test_support opencv_imgproc LABELS unit)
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
