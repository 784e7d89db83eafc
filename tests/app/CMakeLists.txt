# The uavtb command line, run as a user runs it: exit codes, messages,
# outputs of every subcommand.
uavtb_add_test(cli_test SOURCES cli_test.cc cli_tools_test.cc cli_regress_test.cc cli_tune_test.cc
          cli_datagen_test.cc cli_sweep_test.cc
  LIBS uavtb_core uavtb_test_support opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json yaml-cpp
  LABELS cli)
target_compile_definitions(cli_test PRIVATE UAVTB_CLI="$<TARGET_FILE:uavtb>")
add_dependencies(cli_test uavtb)
