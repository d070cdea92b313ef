world: {}
expect:
  - {tick: 1, behavior: inner/catchTurn/catch, calls: [inner.catchTurn.catch.init]}
  - {tick: 2, behavior: inner/catchTurn/catch, calls: [inner.catchTurn.catch.hold]}
  - {tick: 3, behavior: other, calls: [init]}
  - {tick: 5, behavior: other, calls: [idle]}
  - {tick: 6, behavior: inner/catchTurn/catch, calls: [inner.catchTurn.catch.init]}
  - {tick: 8, behavior: inner/catchTurn/turn, calls: [inner.catchTurn.turn.init]}
