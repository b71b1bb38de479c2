# The end-to-end fleet benchmark (bench/end_to_end.sh, docs/performance.md "End to end"):
# Kingston among its buildings for 1200 s of SUMO at 0.1 s, the three test drives plus 120
# equipped vehicles drawn from the background traffic (123 drives; the draw equips about one
# departing vehicle in two, so the 120 have all departed by about 570 s and most of their
# 5-10 min trips end inside the run), canyon on, LC and TC, KF and KF-PCI (four filters per
# vehicle, one variant). Two 40 s outages per vehicle keeping 3 satellites (a full outage for
# LC, a partial one for TC), placed at high speed and in a turn from 60 s into each drive,
# so that drives of about 3 minutes or more are scored.
#   bench/end_to_end.sh build/apps/sumonav
name: bench-kingston-fleet
seed: 42
start_time: 2021-06-16T14:00:00Z
duration_s: 1200
traffic:
  sumocfg: ../maps/kingston/kingston.sumocfg
  step_s: 0.1
  equipped:
    vehicles: [rmc-downtown-loop, highway-run, west-end-arterials]
    random: 120
buildings: ../maps/kingston/buildings.poly.xml
sensors:
  imu: {preset: adi-mems, rate_hz: 100}
gnss:
  constellation: {source: nominal-gps}
  canyon: {enabled: true, nlos: reflect}
outages:
  - auto:
      count: 2
      duration_s: 40
      min_gap_s: 30
      earliest_s: 60
      where: [high_speed, turns]
      visible: 3
nav:
  schemes: [lc2d, tc3d]
  methods: [kf, kf-pci]
