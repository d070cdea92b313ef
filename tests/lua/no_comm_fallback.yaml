# Player 4 without team messages: static supporter at its home (RF), does not go for a ball on
# the other wing (team_test.lua asserts it stays over 50 cm from the ball).
period_ms: 40
kinematic: true
world:
  player: 4
  self: {x: 0, y: 700, theta: 0, confidence: 0.9}
  ball: {seen: true, fieldX: 1500, fieldY: 1200}
  game: {state: playing}
expect:
  - {ticks: [1, 100], behavior: position, requests: {team: {role: supporter, chasing: false, formationPosition: 7}}}
  - {tick: 100, requests: {motion: {kind: walk}}}
