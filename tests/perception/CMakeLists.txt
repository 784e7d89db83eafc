uavtb_add_test(perception_test
  SOURCES synthetic_scene.cc flight_scenario.cc color_blob_detector_test.cc
          leader_tracker_test.cc range_bias_test.cc pipeline_test.cc
  LIBS uavtb_perception opencv_imgproc
  LABELS unit)
