# The rule file picks the strategy from score and time (NUbots 3.4); strategy indices follow
# normal, sweeper, aggressive, offensive, defensive, hold.
period_ms: 40
world:
  player: 3
  ball: {seen: true, fieldX: 600, fieldY: 0}
  game: {state: playing, firstHalf: false, ourScore: 0, theirScore: 2, secsRemaining: 200}
at:
  - {tick: 2, game: {ourScore: 2}}
  - {tick: 3, game: {ourScore: 3, secsRemaining: 100}}
expect:
  - {tick: 1, requests: {team: {strategy: 3}}}
  - {tick: 2, requests: {team: {strategy: 1}}}
  - {tick: 3, requests: {team: {strategy: 5}}}
