# The seed's loosely coupled experiment (section 8, Table 2): 2D RISS/GNSS with the
# ADIS16405-class IMU (adi-mems) on a ~2000 s Kingston drive, eight 120 s GNSS outages placed
# over high speed, slow speed, turns, straights and stops, KF vs KF-PCI on the azimuth.
# The drive is highway-run (RMC, Highway 2, Highway 15, the 401 and back through town),
# cut at 2000 s of driving. Kingston's buildings are on: the receiver sees its canyons.
#   build/apps/sumonav run scenarios/paper-lc2d.yaml
name: paper-lc2d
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
  imu: {preset: adi-mems, rate_hz: 100}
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
outputs:
  paper_tables: true   # the seed paper's Tables 2 and 3 beside ours in the report
  report: true
  tracks: true
  sqlite: true
