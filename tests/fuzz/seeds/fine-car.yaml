# examples/river.yaml with a boat that cannot turn on the spot: it needs a
# 6 m radius to turn and may go astern (Reeds-Shepp), as a real launch does.
# The river is 10 m wide, less than the 12 m a U-turn takes, so between the
# docks (it arrives at the left one heading west and must leave the right
# one heading east) it backs and fills. Its plan's paths are written one
# pose per planner.resolution along its curves (docs/formats.md section 8).
version: 1
name: river-turning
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
  boat:
    terrain: [water]
    footprint: {box: [3.0, 1.2]}
    speed: 2.0
    kinematics: {model: reeds_shepp, turning_radius: 6.0}

robots:
  - {name: truck1, type: truck, start: [10, 30, 0]}
  - {name: truck2, type: truck, start: [90, 30, 3.14159]}
  - {name: boat1,  type: boat,  start: [50, 50, 1.5708]}

templates:
  dock:
    handoff_cost: 4.0
    participants:
      - {type: truck, start: [-8, 0, 0],      goal: [-1.8, 0, 0]}
      - {type: boat,  start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}

placements:
  - {template: dock, pose: [45, 30, 0]}
  - {template: dock, pose: [55, 30, 3.14159]}

tasks:
  - {name: package, start: [5, 30], goal: [95, 30], radius: 1.0}

planner:
  samples: 400
  k: 10
  template_samples: 60
  resolution: 0.00005
  search: astar
