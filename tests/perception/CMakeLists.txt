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
