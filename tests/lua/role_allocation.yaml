# Player 3 with live team messages: NUbots' chasing by modified ball distance, UChile1's role
# transitions (defender -> supporter -> attacker, never defender -> attacker directly).
period_ms: 40
world:
  player: 3
  self: {x: -500, y: 0, theta: 0, confidence: 0.9}
  ball: {seen: true, fieldX: 600, fieldY: 0}
  teammates:
    - {player: 1, x: -2400, y: 0, role: 1, ballDistance: 3000}
    - {player: 2, x: 500, y: 0, role: 3, ballDistance: 100}
  game: {state: playing}
at:
  - tick: 2
    teammates:
      - {player: 1, x: -2400, y: 0, role: 1, ballDistance: 3000}
      - {player: 2, x: 500, y: 0, role: 3, ballDistance: 5000}
  - {tick: 3, self: {x: 1000, y: 0}}
expect:
  - {tick: 1, requests: {team: {chasing: false, role: defender}}}
  - {tick: 2, requests: {team: {chasing: true, role: defender}}}
  - {tick: 3, requests: {team: {chasing: true, role: supporter}}}
  - {tick: 4, requests: {team: {chasing: true, role: attacker}}}
