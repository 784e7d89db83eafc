uavtb_add_test(control_test SOURCES formation_controller_test.cc landing_controller_test.cc
  LIBS uavtb_control LABELS unit)
# Camera gimbal, the leader's radio link and the choice of estimate, turn
# anticipation.
uavtb_add_test(control_link_test SOURCES gimbal_test.cc radio_link_test.cc leader_select_test.cc
          turn_anticipation_test.cc
  LIBS uavtb_control uavtb_sim LABELS unit)
