# A mixed fleet across the river: a lorry (larger, twice as fast) on the
# west bank, a truck on the east bank and a boat. The dock's land part may
# be taken by either road type (type: [truck, lorry]), so the template is
# built for both and the lorry hands the payload to the boat.
version: 1
name: mixed-fleet
seed: 7

world:
  bounds: [0, 0, 100, 60]
  default_terrain: land
  terrain:
    - kind: water
      polygon: [[45, 0], [55, 0], [55, 60], [45, 60]]
  obstacles:
    - polygon: [[20, 20], [25, 20], [25, 30], [20, 30]]
    - polygon: [[72, 38], [80, 38], [80, 44], [72, 44]]

agent_types:
  truck:
    terrain: [land]
    footprint: {box: [2.0, 1.0]}
    speed: 1.5
    angular_speed: 1.0
  lorry:
    terrain: [land]
    footprint: {box: [3.0, 1.4]}
    speed: 3.0
    angular_speed: 0.8
  boat:
    terrain: [water]
    footprint: {box: [3.0, 1.2]}
    speed: 2.0

robots:
  - {name: lorry1, type: lorry, start: [10, 30, 0]}
  - {name: truck2, type: truck, start: [90, 30, 3.14159]}
  - {name: boat1,  type: boat,  start: [50, 50, 1.5708]}

templates:
  dock:
    handoff_cost: 4.0
    participants:
      - {type: [truck, lorry], start: [-8, 0, 0], goal: [-1.8, 0, 0]}
      - {type: boat, start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}

placements:
  - {template: dock, pose: [45, 30, 0]}
  - {template: dock, pose: [55, 30, 3.14159]}

tasks:
  - {name: package, start: [5, 30], goal: [95, 30], radius: 1.0}

planner:
  samples: 400
  k: 10
  template_samples: 60
  resolution: 0.1
  search: astar
