# A small labelled dataset of the leader seen from the follower's nose camera
# (docs/datagen.md): 2 sequences x 100 frames at 640 x 480, each sequence with
# its own formation offset, leader speed, livery, camera pitch and field of
# view, time of day and ground, and a randomly drawn sensor chain.
#   uavtb datagen examples/datagen_leader.yaml --out out/datagen_leader
name: datagen_leader
scenario: ../scenarios/leader_follower_short.yaml
seed: 1
sequences: 2
frames_per_sequence: 100
camera: follower/nose
frame_rate_hz: 10
warmup_s: 2
images: {format: png}
depth: true
masks: true
segmentation: rle
labels:
  min_visible_fraction: 0.05
  min_box_px: 2
  difficult_visible_fraction: 0.5
  difficult_box_px: 6
randomize:
  airframe: {vehicle: leader, classes: all, size_m: [0.8, 2.5]}
  livery: {vehicle: leader, min: [0.1, 0.1, 0.1], max: [1.0, 1.0, 1.0]}
  offset: {x: [-22, -8], y: [-4, 4], z: [-2, 2]}
  speed: [4, 8]
  camera: {fovy_deg: [50, 70], pitch_deg: [-2, 6]}
  environment:
    time_of_day_h: [8, 16.5]
    sun_intensity: [0.8, 1.2]
    ground: [ground, ploughed, meadow, gravel]
    ground_tint: {min: [0.85, 0.85, 0.85], max: [1, 1, 1]}
  injectors:
    - {type: gaussian_noise, variance: {uniform: [0.0005, 0.004]}, probability: 0.5}
    - {type: motion_blur, length: {integer: [3, 9]}, angle_deg: {uniform: [0, 180]}, probability: 0.3}
    - {type: jpeg, quality: {integer: [40, 90]}, probability: 0.5}
