add_library(uavtb_perception
  src/messages.cc
  src/bgsub/approx_median.cc
  src/bgsub/frame_difference.cc
  src/bgsub/mixture_of_gaussians.cc
  src/detect/color_blob_detector.cc
  src/detect/figure_ground.cc
  src/detect/subpixel_extent.cc
  src/identify/feature_identifier.cc
  src/identify/fused_identification.cc
  src/identify/moment_identifier.cc
  src/identify/moment_signature.cc
  src/landing/landing_spot.cc
  src/landing/obstacle_segmentation.cc
  src/landing/running_gaussian.cc
  src/landing/scene_nuc.cc
  src/landing/spot_selection.cc
  src/metrics/assignment.cc
  src/metrics/coco_eval.cc
  src/metrics/mot_file.cc
  src/metrics/mot_metrics.cc
  src/moments/moments.cc
  src/moments/radial.cc
  src/moments/zernike.cc
  src/pipeline/color_blob_pipeline.cc
  src/pipeline/leader_moments_options.cc
  src/pipeline/leader_moments_pipeline.cc
  src/pipeline/leader_moments_search.cc
  src/pipeline/leader_moments_segment.cc
  src/pose/pose_table.cc
  src/pose/pose_table_file.cc
  src/pose/silhouette_match.cc
  src/segment/foreground.cc
  src/segment/noise.cc
  src/stabilize/homography.cc
  src/stabilize/stabilizer.cc
  src/track/leader_tracker.cc
  src/track/mean_shift_tracker.cc)
target_include_directories(uavtb_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Perception sees frames and camera models only: it links render's MuJoCo-free
# headers (frame.h, camera_model.h) but never includes MuJoCo.
target_link_libraries(uavtb_perception PUBLIC uavtb_render opencv_core opencv_imgproc
                                       PRIVATE opencv_video opencv_calib3d opencv_features2d
                                               nlohmann_json::nlohmann_json uavtb_warnings)

# Fixed-point DM642 kernels (ARCHITECTURE.md: Fixed-point kernels): C11, no
# floating point. With GCC on x86 -mgeneral-regs-only makes any float or
# double in these objects a build error.
add_library(uavtb_dm642 STATIC
  src/dm642/bgsub.c
  src/dm642/components.c
  src/dm642/coverage.c
  src/dm642/filters.c
  src/dm642/mean_shift.c
  src/dm642/moments.c
  src/dm642/morphology.c
  src/dm642/zernike.c)
set_target_properties(uavtb_dm642 PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(uavtb_dm642 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(uavtb_dm642 PRIVATE uavtb_warnings)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  target_compile_options(uavtb_dm642 PRIVATE -mgeneral-regs-only)
endif()
# The host side of the kernels: tables built in floating point from the
# float references (on the board, constants computed offline).
# The DM642 timing model (dm642/timing_model.h) is host code too.
# The leader pipeline's DM642 kernels (dm642/leader_kernels.h) adapt OpenCV
# images to the kernels: host code on top of uavtb_perception.
add_library(uavtb_dm642_host STATIC src/dm642/zernike_tables.cc src/dm642/timing_model.cc
                                    src/dm642/leader_kernels.cc src/dm642/leader_mean_shift.cc
                                    src/dm642/leader_pose_table.cc
                                    src/dm642/timed_pipeline.cc)
target_include_directories(uavtb_dm642_host PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(uavtb_dm642_host PUBLIC uavtb_dm642 uavtb_core uavtb_perception
                                       PRIVATE opencv_imgproc uavtb_warnings)
