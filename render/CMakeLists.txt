add_library(uavtb_render
  src/camera_model.cc
  src/gl_context.cc
  src/renderer.cc)
target_include_directories(uavtb_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(uavtb_render PUBLIC uavtb_sim opencv_core
                                   PRIVATE mujoco::mujoco PkgConfig::OSMESA uavtb_warnings)
