# TurtleBot3 World (ROS map_server map, 0.05 m/px, origin (-10, -10) from the yaml): a burger-,
# a waffle-sized and a larger robot. Starts are centres of free pixels (OccupancyMap.pixel_to_world):
# burger (row 150, col 190), waffle (225, 190), carrier (180, 240). Unknown pixels are obstacles.
name: turtlebot3-world
map: ../maps/turtlebot3_world.yaml
waypoint_spacing: 5
robots:
  - name: burger
    radius: 0.1
    actuation_radius: 0.15
    start: [-0.475, 1.675]
  - name: waffle
    radius: 0.2
    actuation_radius: 0.3
    start: [-0.475, -2.075]
  - name: carrier
    radius: 0.35
    actuation_radius: 0.5
    start: [2.025, 0.175]
