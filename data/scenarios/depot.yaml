# Nav2 depot (ROS map_server map, 604 x 307 px at 0.05 m/px, origin (0, 0) from the yaml): four
# robots from a 0.15 m cleaner to a 0.8 m forklift-sized one; the big ones cannot pass between
# the racks. Starts are centres of free pixels (OccupancyMap.pixel_to_world): (row 20, col 20),
# (280, 20), (150, 300), (150, 560).
name: depot
map: ../maps/depot.yaml
waypoint_spacing: 14
robots:
  - name: cleaner
    radius: 0.15
    actuation_radius: 0.3
    start: [1.025, 14.325]
  - name: inspector
    radius: 0.3
    actuation_radius: 0.5
    start: [1.025, 1.325]
  - name: tugger
    radius: 0.5
    actuation_radius: 0.5
    start: [15.025, 7.825]
  - name: forklift
    radius: 0.8
    actuation_radius: 1.0
    start: [28.025, 7.825]
