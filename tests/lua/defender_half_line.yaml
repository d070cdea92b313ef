# Player 2 alone (static defender): stays home while the ball is in the opponent half, clears
# when it comes, and never crosses the half line (team_test.lua asserts x < 0 every cycle).
period_ms: 40
kinematic: true
world:
  player: 2
  self: {x: -600, y: 400, theta: 0, confidence: 0.9}
  ball: {seen: true, fieldX: 1500, fieldY: 300}
  game: {state: playing}
at:
  - {tick: 60, ball: {fieldX: -900, fieldY: -300}}
  - {tick: 140, ball: {fieldX: 200, fieldY: 0}}
expect:
  - {ticks: [1, 59], behavior: position, requests: {team: {role: defender}}}
  - {ticks: [60, 139], some: true, behavior: defenderClear}
  - {ticks: [60, 139], some: true, behavior: shoot}
  - {ticks: [150, 200], behavior: position}
