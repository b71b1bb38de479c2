# The default end-to-end run (scripts/run.sh): Kingston for 1500 s with the three test drives
# and 12 more equipped vehicles drawn from the background traffic, among Kingston's buildings;
# both integration schemes, KF and KF-PCI, three 60 s outages per vehicle placed at high
# speed, in a turn and at a stop, each run with 3 and with 0 satellites. Background trips
# last 5-10 min, so the outages start 120 s into each drive (a shorter PCI training window).
#   build/apps/sumonav run scenarios/kingston-quickstart.yaml
name: kingston-quickstart
seed: 42
start_time: 2021-06-16T14:00:00Z
duration_s: 1500
traffic:
  sumocfg: ../maps/kingston/kingston.sumocfg
  step_s: 0.1
  equipped:
    vehicles: [rmc-downtown-loop, highway-run, west-end-arterials]
    random: 12
buildings: ../maps/kingston/buildings.poly.xml
sensors:
  imu: {preset: adi-mems, rate_hz: 100}
gnss:
  constellation: {source: nominal-gps}
  canyon: {enabled: true, nlos: reflect}
outages:
  - auto:
      count: 3
      duration_s: 60
      min_gap_s: 30
      earliest_s: 120
      where: [high_speed, turns, stops]
      visible: [3, 0]
nav:
  schemes: [lc2d, tc3d]
  methods: [kf, kf-pci]
