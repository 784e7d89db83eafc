uavtb_add_test(control_test SOURCES formation_controller_test.cc LIBS uavtb_control LABELS unit)
