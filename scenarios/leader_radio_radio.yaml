# The leader's path over a radio, and over the camera: radio alone: the follower has no camera, the 1 s fades leave it extrapolating, and after the loss it hovers.
# The leader (a 2 m hexarotor, as in leader_moments.yaml) broadcasts its
# navigation state at 5 Hz, 100 ms late, with 0.5 m of slowly wandering
# relative GNSS error and 0.2 m of noise; from 12 s the link fades for 1 s
# every 8 s, and from 45 s on it is lost (a radio_loss event). The three
# files leader_radio_{vision,radio,both}.yaml differ only in the
# controller's source. Keys: docs/scenarios.md.
name: leader_radio_radio
description: formation from the radio alone, with 1 s fades and the link lost at 45 s
tags: [slow]
seed: 1
duration: 75
physics_dt: 0.002
metrics_after: 10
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

controllers:
  - type: formation
    vehicle: follower
    leader: leader
    source: radio
    rate_hz: 50
    offset: [-20, 0, -3]
    gains: {kp: 0.6, ki: 0.02, kd: 0.1, kff: 1.0}
    limits: {integrator: 2.0, max_speed: 12, max_climb: 3}
    lost: {hold_s: 2}
    radio: {rate_hz: 5, latency_ms: 100, position_sigma_m: 0.2, bias_sigma_m: 0.5, bias_tau_s: 30,
            velocity_sigma: 0.1, dropout_every_s: 8, dropout_s: 1, dropout_start_s: 12,
            fresh_s: 0.5, coast_s: 2}

events:
  - {type: radio_loss, from: 45, to: 75}

expectations:
  - {metric: formation_error_max, min: 2.0}   # radio alone does not hold 2 m

output: {video: false, record_rate_hz: 50}
