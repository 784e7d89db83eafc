add_executable(uavtb main.cc datagen_cli.cc leader_cli.cc)
target_link_libraries(uavtb PRIVATE uavtb_workflows CLI11::CLI11 uavtb_warnings)
