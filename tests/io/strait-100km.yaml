# A strait 20 km wide between two coasts, 100 km x 60 km: on the viewer's
# map a metre is under a hundredth of a pixel, so robots at their true
# size would not show at all (tests/io/check_viewer.py --min-pixels).
version: 1
name: strait-100km
seed: 7

world:
  bounds: [0, 0, 100000, 60000]
  default_terrain: land
  terrain:
    - kind: water
      polygon: [[40000, 0], [60000, 0], [60000, 60000], [40000, 60000]]

agent_types:
  truck:
    terrain: [land]
    footprint: {box: [12.0, 3.0]}
    speed: 20.0
    angular_speed: 1.0
  ferry:
    terrain: [water]
    footprint: {box: [60.0, 16.0]}
    speed: 10.0
    angular_speed: 0.2

robots:
  - {name: truck1, type: truck, start: [10000, 30000, 0]}
  - {name: truck2, type: truck, start: [90000, 30000, 3.14159]}
  - {name: ferry1, type: ferry, start: [50000, 45000, -1.5708]}

templates:
  port:
    handoff_cost: 600.0
    participants:
      - {type: truck, start: [-300, 0, 0], goal: [-10, 0, 0]}
      - {type: ferry, start: [300, 0, 3.14159], goal: [40, 0, 3.14159]}

placements:
  - {template: port, pose: [40000, 30000, 0]}
  - {template: port, pose: [60000, 30000, 3.14159]}

tasks:
  - {name: cargo, start: [5000, 30000], goal: [95000, 30000], radius: 50.0}

planner:
  samples: 200
  resolution: 5.0
