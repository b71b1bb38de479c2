# KF-PCI where a paper-sized gain is expected: the seed's LC drive (paper-lc2d) with its
# ADIS16405-class IMU switched on cold (-5 degC, warming to 30 degC with a 900 s time
# constant). The warm-up drift (the preset's temperature coefficients) is the only sensor
# error that acts (sensors.errors): the question is whether KF-PCI learns a deterministic
# drift the KF's bias model follows with a lag, unconfounded; docs/lc2d.md ("KF-PCI targets")
# has what adding the other sources back does. The KF keeps the tuning of the whole preset.
# KF-PCI trains on pseudo-outages: shadow predictions of the KF started every 10 s and run for
# the 120 s outage length, with the prediction's age and the IMU's temperature change and its
# integral as inputs, and a hold-out gate on the last 60 s of a 600 s window.
#   build/apps/sumonav run scenarios/kfpci-warmup.yaml
name: kfpci-warmup
seed: 42
start_time: 2021-06-16T14:00:00Z
duration_s: 2315
traffic:
  sumocfg: ../maps/kingston/kingston.sumocfg
  step_s: 0.1
  equipped:
    vehicles: [highway-run]
buildings: ../maps/kingston/buildings.poly.xml
sensors:
  imu:
    preset: adi-mems
    rate_hz: 100
    temperature: {start_c: -5, final_c: 30, warmup_tau_s: 900}
  errors: [temperature]            # the other sources drawn, then switched off
  odometer: {ticks_per_rev: 48, wheel_radius_m: 0.31, rate_hz: 10}
gnss:
  constellation: {source: nominal-gps}
  rate_hz: 1
  mask_deg: 10
  canyon: {enabled: true, nlos: reflect}
outages:
  - auto:
      count: 8
      duration_s: 120
      min_gap_s: 60
      earliest_s: 300
      where: [high_speed, slow_speed, turns, straights, stops, high_speed, turns, straights]
      visible: 0
nav:
  schemes: [lc2d]
  methods: [kf, kf-pci, kf-oracle]   # kf-oracle: the ceiling of KF-PCI (reads the truth)
  output_rate_hz: 10
  pci:
    target: pseudo_outage            # horizon_s: the 120 s of the outages
    pseudo_outage: {every_s: 10, reference: posterior}
    inputs: [time_since_outage, temperature_change, temperature_integral]
    memory: 0
    window_s: 600
    validation_s: 60
    validation_max_ratio: 0.7
monte_carlo:
  runs: 20
outputs:
  report: true
  tracks: true
  sqlite: true
