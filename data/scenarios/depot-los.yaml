# Nav2 depot (ROS map_server map, 604 x 307 px at 0.05 m/px, origin (0, 0) from the yaml) with
# mixed reach: an inspector and a tugger whose tools reach little beyond their bodies, and a
# scanner with a 2 m reach whose reach stops at walls and racks (line_of_sight: true). With the
# paper's disk the scanner would "scan" the aisles through the racks; with line of sight those
# goals go to the others or, where nobody can reach them, become unfeasible (report.json
# "line_of_sight"; hollow squares in map.png). Plan it with line_of_sight: false to compare.
# Starts are centres of free pixels (OccupancyMap.pixel_to_world): (row 280, col 20),
# (150, 300), (150, 560), as in depot.yaml.
name: depot-los
map: ../maps/depot.yaml
waypoint_spacing: 14
robots:
  - name: inspector
    radius: 0.3
    actuation_radius: 0.5
    start: [1.025, 1.325]
  - name: tugger
    radius: 0.5
    actuation_radius: 0.5
    start: [15.025, 7.825]
  - name: scanner
    radius: 0.5
    actuation_radius: 2.0
    line_of_sight: true
    start: [28.025, 7.825]
