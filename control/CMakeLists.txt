add_library(uavtb_control
  src/formation_controller.cc
  src/gimbal.cc
  src/landing_controller.cc
  src/leader_select.cc
  src/radio_link.cc)
target_include_directories(uavtb_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uavtb_control PUBLIC uavtb_perception PRIVATE uavtb_warnings)
