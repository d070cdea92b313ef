# Penalty shoot-out: AtMAX approaches carefully and plays its one strong shot.
period_ms: 40
kinematic: true
world:
  player: 3
  self: {x: 1000, y: 0, theta: 0, confidence: 0.9}
  ball: {seen: true, fieldX: 1500, fieldY: 0}
  game: {state: playing}
expect:
  - {ticks: [1, 3], behavior: carefulApproach}
  - {ticks: [2, 120], some: true, behavior: strongShot, requests: {motion: {kind: keyframe, name: chest_shot}}}
