# Lab (the authors' later experiments), waypoint density H (s_r = 10 px), from the paper's scenario table
# (../../../shared/reference/map_transform/README.md): robot radii equal actuation radii.
name: lab-high
map: ../maps/lab.png
resolution: 0.1
waypoint_spacing: 10
robots:
  - name: robot1
    radius: 0.4
    actuation_radius: 0.4
    start: [8.0, 8.0]
  - name: robot2
    radius: 0.7
    actuation_radius: 0.7
    start: [4.0, 8.0]
  - name: robot3
    radius: 1.5
    actuation_radius: 1.5
    start: [6.0, 6.0]
