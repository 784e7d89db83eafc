add_library(uavtb_sim
  src/airframe_catalogue.cc
  src/airframe_validate.cc
  src/airframes.cc
  src/autopilot.cc
  src/environment.cc
  src/layout.cc
  src/path_fillet.cc
  src/mjcf_composer.cc
  src/navigation.cc
  src/wind.cc
  src/world.cc)
target_include_directories(uavtb_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(uavtb_sim PUBLIC uavtb_core PRIVATE mujoco::mujoco uavtb_warnings)
