# The CI regression gate (docs/regress.md): Kingston's three test drives among its buildings,
# both integration schemes, KF and KF-PCI, two 30 s outages each run with 3 and with 0
# satellites. The test drives depart at 300-360 s, so the outages come 80 s or more into each
# drive (past the PCI's 60 s minimum training). Short on purpose: 48 metric rows in about 3 s
# (up to 7 s on a loaded two-core machine); no report or tracks.
#   build/apps/sumonav regress scenarios/ci-regress.yaml --baseline baselines/ci-regress.json
#   build/apps/sumonav regress scenarios/ci-regress.yaml --baseline baselines/ci-regress.json --update
name: ci-regress
seed: 42
start_time: 2021-06-16T14:00:00Z
duration_s: 560
traffic:
  sumocfg: ../maps/kingston/kingston.sumocfg
  step_s: 0.1
  equipped:
    vehicles: [rmc-downtown-loop, highway-run, west-end-arterials]
buildings: ../maps/kingston/buildings.poly.xml
sensors:
  imu: {preset: adi-mems, rate_hz: 100}
gnss:
  constellation: {source: nominal-gps}
  canyon: {enabled: true, nlos: reflect}
outages:
  - {start_s: 440, duration_s: 30, visible: [3, 0]}
  - {start_s: 510, duration_s: 30, visible: [3, 0]}
nav:
  schemes: [lc2d, tc3d]
  methods: [kf, kf-pci]
outputs: {report: false, tracks: false}
