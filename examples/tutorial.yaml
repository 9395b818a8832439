# The README's tutorial, step by step: a crate goes from the mainland to an
# island in a lake. A truck drives it to a jetty, a boat ferries it across, a
# second truck on the island takes it to its goal.
version: 1
name: island
seed: 1

world:
  bounds: [0, 0, 100, 60]        # xmin, ymin, xmax, ymax in metres
  default_terrain: land          # what lies where no region says otherwise
  terrain:
    - kind: water                # the lake ...
      polygon: [[30, 8], [75, 8], [75, 52], [30, 52]]
      holes:                     # ... with an island in it (land again)
        - [[48, 20], [62, 20], [62, 40], [48, 40]]
  obstacles:
    - polygon: [[12, 36], [20, 36], [20, 44], [12, 44]]   # a shed

agent_types:
  truck:
    terrain: [land]
    footprint: {box: [2.0, 1.0]}  # length along the heading, width
    speed: 1.5                    # m/s
    angular_speed: 1.0            # rad/s
  boat:
    terrain: [water]
    footprint: {box: [3.0, 1.2]}
    speed: 2.0

robots:
  - {name: mainland, type: truck, start: [8, 30, 0]}
  - {name: islander, type: truck, start: [57, 34, 0]}
  - {name: ferry,    type: boat,  start: [40, 14, 1.5708]}

templates:
  jetty:                          # a hand-off between a truck and a boat
    handoff_cost: 5.0             # seconds
    participants:                 # poses in the template's frame, x pointing into the water
      - {type: truck, start: [-8, 0, 0],      goal: [-1.8, 0, 0]}
      - {type: boat,  start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}

placements:
  - {template: jetty, pose: [30, 30, 0]}        # the mainland's shore, facing east
  - {template: jetty, pose: [48, 30, 3.14159]}  # the island's west shore, facing west

tasks:
  - {name: crate, start: [4, 30], goal: [55, 26], radius: 1.0}

planner:
  samples: 400
