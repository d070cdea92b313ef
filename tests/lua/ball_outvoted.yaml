# Player 3 "sees" a ball 1.1 m ahead while two teammates see it together 1 m behind it, in front
# of the own goal (a false sighting up close). Their ball outvotes its own: it does not
# claim the chase. Once they see the ball where it does, it is the nearest and chases.
period_ms: 40
world:
  player: 3
  self: {x: -500, y: 0, theta: 0, confidence: 0.9}
  ball: {seen: true, fieldX: 600, fieldY: 0}
  teamBall: {valid: true, x: -1480, y: -280, confidence: 0.8}
  teammates:
    - {player: 2, x: -1300, y: 0, role: 2, ballX: -1500, ballY: -300, ballConfidence: 0.8, ballDistance: 1500}
    - {player: 4, x: -2000, y: 500, role: 4, ballX: -1450, ballY: -250, ballConfidence: 0.8, ballDistance: 1600}
  game: {state: playing}
at:
  - tick: 2
    teammates:
      - {player: 2, x: -1300, y: 0, role: 2, ballX: 620, ballY: 10, ballConfidence: 0.8, ballDistance: 1500}
      - {player: 4, x: -2000, y: 500, role: 4, ballX: 580, ballY: -20, ballConfidence: 0.8, ballDistance: 1600}
expect:
  - {tick: 1, requests: {team: {chasing: false}}}
  - {tick: 2, requests: {team: {chasing: true}}}
