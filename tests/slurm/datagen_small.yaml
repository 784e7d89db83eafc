# The single-node Slurm test's dataset (tests/slurm/single_node_test.sh):
# 4 shards of a few short sequences, so the job array and the merge finish
# in about a minute on a 2-core machine.
name: slurm_small
scenario: ../../scenarios/leader_follower_short.yaml
seed: 5
sequences: 8
frames_per_sequence: 3
frame_rate_hz: 5
warmup_s: 1
