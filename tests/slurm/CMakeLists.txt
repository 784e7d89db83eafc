# Single-node Slurm test of the deploy/slurm scripts (label slurm): starts a
# private munged, slurmctld and slurmd, renders a 4-shard dataset and a tune
# through them and compares both with one-process runs. Skipped (exit 77)
# without root or without the slurm-wlm and munge packages. docs/cluster.md.
add_test(NAME slurm_single_node
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/single_node_test.sh $<TARGET_FILE:uavtb>
          ${CMAKE_CURRENT_SOURCE_DIR}/datagen_small.yaml ${CMAKE_CURRENT_SOURCE_DIR}/tune_small.yaml)
# Serial: the Slurm jobs use every core. The script's own timeouts end well
# before TIMEOUT, so its clean-up always runs.
set_tests_properties(slurm_single_node PROPERTIES
  LABELS slurm SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 5400)
