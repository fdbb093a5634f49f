# The depot cleaning fleet of depot-fleet.yaml (mop, UV lamp, scrubber) asked to clean only
# part of the depot: the west floor (less a hole around a pillar) and a kitchen area (cover
# zones, an area selection), not the charging bay (skip), never driving the forklift lane
# (a keepout zone) nor the areas of a Nav2 keepout filter mask (depot_keepout.yaml, its own
# 0.1 m/px grid and origin, resampled onto the 0.05 m/px map). Zones: ../zones/depot-zones.geojson.
# Capabilities: the kitchen zone requires [mop, uv], so each kitchen goal is mopped by the mop
# and dosed by the UV lamp; every other goal needs one robot of any kind (default_require).
name: depot-zones
map: ../maps/depot.yaml
waypoint_spacing: 14
connectivity: 4
robots:
  - name: mop
    capabilities: [mop]
    radius: 0.25
    actuation_radius: 0.25
    line_of_sight: false
    start: [1.025, 1.325]
    speed: 0.4
    actuation_time: 2.0
    stop_time: 1.0
    clearance: 0.1
    finish: start
  - name: uv
    capabilities: [uv]
    radius: 0.35
    actuation_radius: 2.0
    line_of_sight: true
    start: [15.025, 7.825]
    speed: 0.3
    actuation_time: 5.0
    stop_time: 0.0
    clearance: 0.1
    finish: [3.025, 1.325]
  - name: scrubber
    capabilities: [scrub]
    radius: 0.5
    actuation_radius: 0.5
    start: [28.025, 7.825]
    speed: 0.6
    actuation_time: 1.5
    clearance: 0.05
zones: ../zones/depot-zones.geojson
keepout_mask: ../maps/depot_keepout.yaml
