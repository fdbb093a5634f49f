# MutEx (mutually exclusive), waypoint density L (s_r = 15 px), from the paper's scenario table
# (../../../shared/reference/map_transform/README.md): robot radii equal actuation radii.
name: mutex-low
map: ../maps/mutually_exclusive.png
resolution: 0.1
waypoint_spacing: 15
robots:
  - name: robot1
    radius: 1.5
    actuation_radius: 1.5
    start: [4.6, 4.4]
  - name: robot2
    radius: 1.5
    actuation_radius: 1.5
    start: [4.6, 11.0]
  - name: robot3
    radius: 1.5
    actuation_radius: 1.5
    start: [4.6, 17.6]
