# Player 3 alone (no team messages: static attacker) walks to the ball and shoots.
period_ms: 40
kinematic: true
world:
  player: 3
  self: {x: 0, y: 0, theta: 0, confidence: 0.9}
  ball: {seen: true, fieldX: 900, fieldY: 200}
  game: {state: playing}
expect:
  - {tick: 1, requests: {team: {role: attacker, chasing: true}}}
  - {ticks: [1, 5], behavior: approach}
  - {tick: 3, requests: {motion: {kind: walk, vx: {gt: 50}}}}
  - {ticks: [2, 150], some: true, behavior: shoot, requests: {motion: {kind: keyframe, name: {contains: "shot_"}}}}
