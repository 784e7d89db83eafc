# Leader following with the image-moment pipeline of Mandava, Regentova and
# Selvaraj: the follower keeps 20 m behind and 3 m below a 2 m hexarotor
# (the catalogue's hexa_550, flown as the testbed quadrotor) from its
# gimballed nose camera alone, through ego-motion stabilisation,
# approximate-median background subtraction, Zernike identification, mean
# shift tracking and a Zernike pose look-up table (Database-2 grid, rendered
# from the leader's airframe when the run is built). 3 m below, the follower
# sees its leader against the sky rather than on the horizon. The leader
# flies east, turns 45 degrees left, then 60 degrees right.
# Keys: docs/scenarios.md.
name: leader_moments_dm642_latency
description: follower holds 20 m behind a hexarotor through two turns, from the leader_moments pipeline
tags: [slow]
seed: 1
duration: 80
physics_dt: 0.002
metrics_after: 5
world: open_field.xml
vehicle_template: quadrotor.xml

vehicles:
  - name: leader
    start: {position: [0, 0, 30], yaw_deg: 0}
    livery: [1.0, 0.35, 0.0]
    airframe: {class: hexa_550, size_m: 2.0}
    autopilot: {turn_radius_m: 40}   # coordinated turns instead of sharp corners
    path:
      - {position: [150, 0, 30], speed: 6}
      - {position: [270, 120, 30], speed: 6}
      - {position: [560, 40, 30], speed: 6}   # beyond the run: the leader never stops
  - name: follower
    start: {position: [-20, 0, 27], yaw_deg: 0}
    livery: [0.2, 0.4, 0.85]

cameras:
  - name: nose
    vehicle: follower
    mount: {position: [0.15, 0, 0], rpy_deg: [0, 3, 0]}
    fovy_deg: 60
    width: 640
    height: 480
    rate_hz: 15
    perception:
      pipeline: leader_moments
      target: leader
      bgsub: approx_median
      identify: zernike
      track: meanshift
      pose: zernike_lut
      db: 2
      tracker: {leader_span_m: 2.0}
      arithmetic: dm642
      latency: dm642_model

controllers:
  - type: formation
    vehicle: follower
    camera: nose
    rate_hz: 50
    offset: [-20, 0, -3]
    gains: {kp: 0.6, ki: 0.02, kd: 0.1, kff: 1.0}
    limits: {integrator: 2.0, max_speed: 12, max_climb: 3}
    lost: {hold_s: 2}
    gimbal: {max_rate_deg_s: 60, pan_limit_deg: 90, tilt_limit_deg: 45}

expectations:
  - {metric: formation_error_rms, max: 1.0}
  - {metric: turn_detection_delay_s, max: 1.0}
  - {metric: longest_lost_s, max: 0.5}

output: {video: true, record_rate_hz: 50, video_camera: follower/nose}
