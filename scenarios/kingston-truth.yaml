# The Kingston map's three test drives (seed paper section 8: high and slow speeds, turns,
# straight portions and stops), SUMO-driven with the map's background traffic.
#   build/apps/sumonav truth scenarios/kingston-truth.yaml --out results/runs/kingston-truth
name: kingston-truth
seed: 42
start_time: 2021-06-16T14:00:00Z
duration_s: 3000
traffic:
  sumocfg: ../maps/kingston/kingston.sumocfg
  step_s: 0.1
  equipped:
    vehicles: [rmc-downtown-loop, highway-run, west-end-arterials]
buildings: ../maps/kingston/buildings.poly.xml
truth:
  rate_hz: 100
