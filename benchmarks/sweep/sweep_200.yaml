# The benchmark's sweep: 4 shipped sites x 50 teams (small 1-5, medium 0-4, large 0-1) = 200
# runs, spread starts, Load-Balance, seconds.
name: bench-200
sites:
  - scenario: ../../data/scenarios/corridor-low.yaml
  - scenario: ../../data/scenarios/turtlebot3-world.yaml
  - scenario: ../../data/scenarios/maze-128.yaml
  - scenario: ../../data/scenarios/lab-low.yaml
robots:
  - name: small
    radius: 0.1
    actuation_radius: 0.2
    speed: 0.4
    cost: 5000
    count: [1, 5]
  - name: medium
    radius: 0.2
    actuation_radius: 0.35
    speed: 0.5
    cost: 9000
    count: [0, 4]
  - name: large
    radius: 0.3
    actuation_radius: 0.5
    speed: 0.6
    cost: 15000
    counts: [0, 1]
starts: {mode: spread, seed: 0}
strategies: [lb]
objectives: [seconds]
shift_s: 1800
time_limit_s: 120
