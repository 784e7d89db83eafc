# The single-node Slurm test's tune (tests/slurm/single_node_test.sh): a
# two-point grid over kp on the 15 s scenario and one seed, so the batch is
# a 3-task array (the scenario's own gains and the two points).
scenario: ../../scenarios/leader_follower_short.yaml
seeds: [1]
gains:
  kp: [0.3, 0.9]
cost:
  formation_error_rms: 1.0
method: grid
grid_points: 2
budget: 2
