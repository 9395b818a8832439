# A ferry that cannot turn on the spot, in a channel too narrow to turn in:
# it goes forward only (Dubins) and turns no tighter than 4 m, so a U-turn
# takes more than the channel's 8 m. It lies alongside each quay heading
# north along the bank, as a real ferry does, so from its mooring it first
# runs south past the first quay to the turning basin at the channel's
# end, turns there, and comes back. A Reeds-Shepp truck on each bank brings
# and takes the crate. A car that cannot reverse reaches a pose nearer than
# its turning radius mostly by a loop, so its roadmap joins each sample to
# the poses its curves reach soonest among those within two radii
# (docs/design.md, "Vehicles that cannot turn on the spot").
version: 1
name: ferry-channel
seed: 7

world:
  bounds: [0, 0, 100, 90]
  default_terrain: land
  terrain:
    - kind: water
      polygon: [[46, 30], [46, 90], [54, 90], [54, 30], [64, 30], [64, 0], [36, 0], [36, 30]]
  obstacles:
    - polygon: [[18, 38], [24, 38], [24, 52], [18, 52]]
    - polygon: [[76, 68], [82, 68], [82, 82], [76, 82]]

agent_types:
  truck:
    terrain: [land]
    footprint: {box: [2.0, 1.0]}
    speed: 1.5
    kinematics: {model: reeds_shepp, turning_radius: 3.0}
  ferry:
    terrain: [water]
    footprint: {box: [3.0, 1.2]}
    speed: 2.0
    kinematics: {model: dubins, turning_radius: 4.0}

robots:
  - {name: truck1, type: truck, start: [8, 45, 0]}
  - {name: truck2, type: truck, start: [92, 75, 3.14159]}
  - {name: ferry1, type: ferry, start: [50, 84, -1.5708]}

# A quay on each bank: the truck backs onto it from the land, the ferry
# lies alongside heading north, 2.5 m off the bank.
templates:
  west_quay:
    handoff_cost: 4.0
    participants:
      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}
      - {type: ferry, start: [2.5, -8, 1.5708], goal: [2.5, 0, 1.5708]}
  east_quay:
    handoff_cost: 4.0
    participants:
      - {type: truck, start: [8, 0, 3.14159], goal: [1.8, 0, 3.14159]}
      - {type: ferry, start: [-2.5, -8, 1.5708], goal: [-2.5, 0, 1.5708]}

placements:
  - {template: west_quay, pose: [46, 45, 0]}
  - {template: east_quay, pose: [54, 75, 0]}

tasks:
  - {name: crate, start: [4, 45], goal: [96, 75], radius: 1.0}

planner:
  samples: 1500
  k: 10
  template_samples: 60
  resolution: 0.1
