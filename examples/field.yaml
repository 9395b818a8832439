# The paper's experiment (ii), homogeneous optional cooperation (Section V-B1):
# an open 100 m x 60 m field without water and two trucks, one near the task's
# start and one near its goal, with one hand-off template between them. One
# truck can do the task alone; handing over may be faster.
version: 1
name: field
seed: 7

world:
  bounds: [0, 0, 100, 60]
  default_terrain: land
  obstacles:
    - polygon: [[30, 10], [36, 10], [36, 22], [30, 22]]
    - polygon: [[64, 38], [70, 38], [70, 50], [64, 50]]

agent_types:
  truck:
    terrain: [land]
    footprint: {box: [2.0, 1.0]}
    speed: 1.5
    angular_speed: 1.0

robots:
  - {name: truck1, type: truck, start: [8, 30, 0]}
  - {name: truck2, type: truck, start: [92, 30, 3.14159]}

templates:
  meet:
    handoff_cost: 3.0
    participants:
      - {type: truck, start: [-8, 0, 0],      goal: [-1.5, 0, 0]}
      - {type: truck, start: [8, 0, 3.14159], goal: [1.5, 0, 3.14159]}

placements:
  - {template: meet, pose: [50, 30, 0]}

tasks:
  - {name: package, start: [5, 30], goal: [95, 30], radius: 1.0}

planner:
  samples: 400
  k: 10
  template_samples: 60
  resolution: 0.1
