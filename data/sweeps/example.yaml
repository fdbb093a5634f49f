# Which fleet covers these floors within the shift at the lowest cost? Two shipped sites, three
# robot types in ranges of numbers, spread starts: 2 sites x 17 teams x 1 strategy = 34 runs.
# actmap sweep data/sweeps/example.yaml --out out/example-sweep
name: example
sites:
  - scenario: ../scenarios/corridor-low.yaml   # its map, resolution and waypoint spacing
  - name: turtlebot3
    map: ../maps/turtlebot3_world.yaml          # a ROS map carries its own resolution
    waypoint_spacing: 6
robots:
  - name: mop
    radius: 0.3
    actuation_radius: 0.3
    speed: 0.4
    actuation_time: 2.0
    cost: 8000
    count: [0, 2]
  - name: scrubber
    radius: 0.6
    actuation_radius: 0.8
    speed: 0.6
    actuation_time: 1.0
    cost: 20000
    count: [0, 2]
  - name: uv
    radius: 0.25
    actuation_radius: 1.0
    line_of_sight: true
    speed: 0.3
    actuation_time: 3.0
    cost: 30000
    counts: [0, 1]
starts: {mode: spread, seed: 0}
strategies: [lb]
objectives: [seconds]
seeds: [0]
shift_s: 1800
time_limit_s: 60
