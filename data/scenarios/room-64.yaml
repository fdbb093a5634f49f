# Moving AI room-64-64-8 (64 x 64 cells, 7 x 7 rooms joined by 1-cell doors), read at 0.1 m per
# cell. Only robots of radius 0 pass the doors: two point robots with 1 and 2 px actuation roam
# the whole map, a 1 px robot with a 4 px arm is confined to its room (row 33, col 27).
# Starts are cell centres (OccupancyMap.pixel_to_world): (3, 3), (60, 60), (33, 27).
name: room-64
map: ../maps/room-64-64-8.map
resolution: 0.1
waypoint_spacing: 3
robots:
  - name: crawler
    radius: 0.0
    actuation_radius: 0.1
    start: [0.35, 6.05]
  - name: sweeper
    radius: 0.0
    actuation_radius: 0.2
    start: [6.05, 0.35]
  - name: arm
    radius: 0.1
    actuation_radius: 0.4
    start: [2.75, 3.05]
