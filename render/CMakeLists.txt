add_library(uavtb_render
  src/camera_model.cc
  src/gl_context.cc
  src/inject/injector.cc
  src/inject/motion_blur.cc
  src/inject/noise.cc
  src/labels.cc
  src/pixel_convert.cc
  src/renderer.cc
  src/scene_render.cc
  src/view_frustum.cc)
target_include_directories(uavtb_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(uavtb_render PUBLIC uavtb_sim opencv_core
                                   PRIVATE opencv_imgproc mujoco::mujoco PkgConfig::OSMESA
                                           uavtb_warnings)
