# Extremities (Extrem), waypoint density H (s_r = 10 px), from the paper's scenario table
# (../../../shared/reference/map_transform/README.md): robot radii equal actuation radii.
name: extremities-high
map: ../maps/extremities.png
resolution: 0.1
waypoint_spacing: 10
robots:
  - name: robot1
    radius: 0.6
    actuation_radius: 0.6
    start: [8.0, 30.0]
  - name: robot2
    radius: 1.5
    actuation_radius: 1.5
    start: [8.0, 35.0]
  - name: robot3
    radius: 2.0
    actuation_radius: 2.0
    start: [8.0, 45.0]
  - name: robot4
    radius: 2.5
    actuation_radius: 2.5
    start: [8.0, 55.0]
