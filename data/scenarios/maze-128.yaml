# Moving AI maze-128-128-10 (128 x 128 cells, corridors about 10 cells wide), read at 0.1 m per
# cell. Radii 1-4 px: the 1 and 2 px robots reach the whole maze, the 3 and 4 px robots only
# part of it (narrowings). Starts are cell centres (OccupancyMap.pixel_to_world): (5, 5),
# (124, 124), (16, 30), (6, 100).
name: maze-128
map: ../maps/maze-128-128-10.map
resolution: 0.1
waypoint_spacing: 4
robots:
  - name: r1
    radius: 0.1
    actuation_radius: 0.2
    start: [0.55, 12.25]
  - name: r2
    radius: 0.2
    actuation_radius: 0.3
    start: [12.45, 0.35]
  - name: r3
    radius: 0.3
    actuation_radius: 0.4
    start: [3.05, 11.15]
  - name: r4
    radius: 0.4
    actuation_radius: 0.5
    start: [10.05, 12.15]
