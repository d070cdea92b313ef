# Player 2, the defender (last field player), is picked as the chaser by the modified ball
# distances: it goes for a ball in its own half 1.1 m away, which it would leave to the others
# otherwise (it engages by itself only within 900 mm). Once a teammate reports a smaller distance
# it is no longer the chaser and goes back to its home.
period_ms: 40
world:
  player: 2
  self: {x: -1400, y: 600, theta: 0, confidence: 0.9}
  ball: {seen: true, fieldX: -1500, fieldY: -500}
  teammates:
    - {player: 1, x: -2450, y: 0, role: 1, ballDistance: 1000000}
    - {player: 3, x: 200, y: -300, role: 3, ballDistance: 2500}
    - {player: 4, x: 500, y: 600, role: 4, ballDistance: 2600}
  game: {state: playing}
at:
  - tick: 3
    teammates:
      - {player: 1, x: -2450, y: 0, role: 1, ballDistance: 1000000}
      - {player: 3, x: -1300, y: -400, role: 3, ballDistance: 100}
      - {player: 4, x: 500, y: 600, role: 4, ballDistance: 2600}
expect:
  - {ticks: [1, 2], behavior: defenderClear, requests: {team: {role: defender, chasing: true}}}
  - {ticks: [3, 4], behavior: position, requests: {team: {chasing: false}}}
