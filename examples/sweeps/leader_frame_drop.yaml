# Where the leader pipelines break under dropped frames: both pipelines, 40 s of each
# one's scenario, seeds 1-3, the defect alone on the follower's nose camera
# (docs/sweep.md). Run: build/bin/uavtb sweep examples/sweeps/leader_frame_drop.yaml -j 2
name: leader_frame_drop
tags: [slow, breakdown]
scenario: ../../scenarios/leader_moments.yaml
seeds: [1, 2, 3]
set: {duration: 40}
variants:
  - {name: leader_moments}
  - {name: color_blob, scenario: ../../scenarios/leader_follower.yaml}
metrics:
  - {metric: formation_error_rms, max: 1.5}
  - {metric: longest_lost_s, max: 1.0}
  - {metric: range_error_rms}
axes:
  - key: cameras[follower/nose].injectors[+frame_drop].probability
    label: frame drop probability
    levels: [none, 0.1, 0.2, 0.3, 0.5]
