add_library(uavtb_perception
  src/messages.cc
  src/pipeline.cc
  src/leader_moments_pipeline.cc
  src/leader_moments_pipeline_options.cc
  src/leader_moments_pipeline_search.cc
  src/leader_moments_pipeline_segment.cc
  src/bgsub/approx_median.cc
  src/bgsub/frame_difference.cc
  src/bgsub/mixture_of_gaussians.cc
  src/detect/color_blob_detector.cc
  src/detect/subpixel_extent.cc
  src/identify/feature_identifier.cc
  src/identify/moment_identifier.cc
  src/identify/moment_signature.cc
  src/metrics/assignment.cc
  src/metrics/mot_metrics.cc
  src/moments/moments.cc
  src/moments/radial.cc
  src/moments/zernike.cc
  src/pose/pose_table.cc
  src/pose/pose_table_file.cc
  src/stabilize/stabilizer.cc
  src/track/leader_tracker.cc
  src/track/mean_shift_tracker.cc)
target_include_directories(uavtb_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Perception sees frames and camera models only: it links render's MuJoCo-free
# headers (frame.h, camera_model.h) but never includes MuJoCo.
target_link_libraries(uavtb_perception PUBLIC uavtb_render opencv_core opencv_imgproc
                                       PRIVATE opencv_video opencv_calib3d opencv_features2d
                                               uavtb_warnings)
