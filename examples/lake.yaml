# The paper's experiment (iii), heterogeneous optional cooperation
# (Section V-B2): a 120 m x 80 m world with an irregular lake (about 60 m x
# 44 m) between the task's start and goal that does not cut the land, so a
# truck may drive around it or hand the payload to the boat. One truck on
# either side of the lake, the boat on it, a dock on its left and right shores.
version: 1
name: lake
seed: 7

world:
  bounds: [0, 0, 120, 80]
  default_terrain: land
  terrain:
    - kind: water
      polygon: [[30, 40], [34, 28], [46, 19], [60, 18], [74, 19], [86, 28], [90, 40],
                [86, 52], [74, 61], [60, 62], [46, 61], [34, 52]]
  obstacles:
    - polygon: [[14, 60], [22, 60], [22, 68], [14, 68]]
    - polygon: [[98, 10], [106, 10], [106, 18], [98, 18]]

agent_types:
  truck:
    terrain: [land]
    footprint: {box: [2.0, 1.0]}
    speed: 1.5
    angular_speed: 1.0
  boat:
    terrain: [water]
    footprint: {box: [3.0, 1.2]}
    speed: 3.0

robots:
  - {name: truck1, type: truck, start: [10, 40, 0]}
  - {name: truck2, type: truck, start: [110, 40, 3.14159]}
  - {name: boat1,  type: boat,  start: [60, 50, 0]}

templates:
  dock:
    handoff_cost: 4.0
    participants:
      - {type: truck, start: [-8, 0, 0],      goal: [-1.8, 0, 0]}
      - {type: boat,  start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}

placements:
  - {template: dock, pose: [30, 40, 0]}
  - {template: dock, pose: [90, 40, 3.14159]}

tasks:
  - {name: package, start: [5, 40], goal: [115, 40], radius: 1.0}

planner:
  samples: 500
  k: 10
  template_samples: 60
  resolution: 0.1
