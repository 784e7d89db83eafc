uavtb_add_test(control_test SOURCES formation_controller_test.cc LIBS uavtb_control LABELS unit)
# Camera gimbal, the leader's radio link (source selection), turn anticipation.
uavtb_add_test(control_link_test SOURCES gimbal_test.cc leader_link_test.cc turn_anticipation_test.cc
  LIBS uavtb_control uavtb_sim LABELS unit)
