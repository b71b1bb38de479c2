# The seed's tightly coupled experiment (section 9, Table 3): 3D RISS/GNSS on pseudoranges
# and pseudorange rates, a drive starting at the Royal Military College, six 60 s partial
# outages placed during good GNSS availability (open sky: the canyon is off), each run with
# 3, 2, 1 and 0 visible satellites on the same sensor streams, KF vs KF-PCI on the residual
# pseudorange errors. Our longest RMC drive is rmc-downtown-loop, 2405 s (the paper's ~3000 s).
#   build/apps/sumonav run scenarios/paper-tc3d.yaml
name: paper-tc3d
seed: 42
start_time: 2021-06-16T14:00:00Z
duration_s: 2710
traffic:
  sumocfg: ../maps/kingston/kingston.sumocfg
  step_s: 0.1
  equipped:
    vehicles: [rmc-downtown-loop]
buildings: ../maps/kingston/buildings.poly.xml
sensors:
  imu: {preset: adi-mems, rate_hz: 100}
  odometer: {ticks_per_rev: 48, wheel_radius_m: 0.31, rate_hz: 10}
gnss:
  constellation: {source: nominal-gps}
  rate_hz: 1
  mask_deg: 10
  canyon: {enabled: false}
outages:
  - auto:
      count: 6
      duration_s: 60
      min_gap_s: 200
      earliest_s: 300
      visible: [3, 2, 1, 0]
nav:
  schemes: [tc3d]
  methods: [kf, kf-pci, kf-oracle]   # kf-oracle: the ceiling of KF-PCI (reads the truth)
  output_rate_hz: 10
outputs:
  paper_tables: true   # the seed paper's Tables 2 and 3 beside ours in the report
  report: true
  tracks: true
  sqlite: true
