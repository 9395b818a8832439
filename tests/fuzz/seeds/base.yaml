version: 1
world:
  bounds: [0, 0, 100, 60]
  default_terrain: land
  terrain:
    - kind: water
      polygon: [[45, 0], [55, 0], [55, 60], [45, 60]]
  obstacles:
    - polygon: [[20, 20], [25, 20], [25, 30], [20, 30]]
agent_types:
  truck:
    terrain: [land]
    footprint: {box: [2.0, 1.0]}
    speed: 1.5
  boat:
    terrain: [water]
    footprint: {circle: 0.6}
    speed: 2.0
robots:
  - {name: truck1, type: truck, start: [10, 30, 0]}
  - {name: boat1, type: boat, start: [50, 50, 1.5708]}
templates:
  dock:
    handoff_cost: 4.0
    participants:
      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}
      - {type: boat, start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}
placements:
  - {template: dock, pose: [45, 30, 0]}
tasks:
  - {name: package, start: [5, 30], goal: [95, 30], radius: 1.0}
planner:
  samples: 400
