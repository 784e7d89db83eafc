uavtb_add_test(sim_test
  SOURCES airframes_test.cc airframe_skin_test.cc autopilot_test.cc path_fillet_test.cc composer_test.cc
          flight_test.cc world_test.cc worlds_test.cc environment_test.cc navigation_test.cc
          layout_test.cc
  LIBS uavtb_sim uavtb_test_support mujoco::mujoco
  LABELS unit)
