# The fleet benchmark with streaming drives (truth.streaming; docs/truth.md "Streaming drives",
# docs/performance.md "Streaming drives"): scenarios/bench-kingston-fleet.yaml's traffic,
# sensors and filters, with the two study outages at scenario times (400 s and 700 s, 40 s
# keeping 3 satellites) instead of auto-placed ones, which a streaming drive cannot take.
# bench/streaming_agreement.sh runs it with streaming on and off from one recording and
# compares every outage error.
#   bench/streaming_agreement.sh build/apps/sumonav
name: bench-kingston-fleet-streaming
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
truth: {streaming: true}
sensors:
  imu: {preset: adi-mems, rate_hz: 100}
gnss:
  constellation: {source: nominal-gps}
  canyon: {enabled: true, nlos: reflect}
outages:
  - {start_s: 400, duration_s: 40, visible: 3}
  - {start_s: 700, duration_s: 40, visible: 3}
nav:
  schemes: [lc2d, tc3d]
  methods: [kf, kf-pci]
