# The negative control of the KF-PCI targets: the seed's LC drive with its ADIS16405-class IMU
# acting only through its stochastic errors, bias instability and angle random walk, which no
# input predicts. The KF-PCI of kfpci-warmup.yaml (pseudo-outage target, hold-out gate) must
# then change nothing: its improvement's confidence interval contains 0 or lies within +-5 %
# (docs/lc2d.md, "KF-PCI targets"). The KF keeps the tuning of the whole preset.
#   build/apps/sumonav run scenarios/kfpci-negative-control.yaml
name: kfpci-negative-control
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
  errors: [bias_instability, arw]  # the other sources drawn, then switched off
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
