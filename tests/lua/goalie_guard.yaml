# Player 1 in front of its goal sees a fast ball coming: guard_combo = guard_down then guard_up.
# The goalie dives once two frames in a row see the shot coming (the first frame side-steps).
period_ms: 40
kinematic: true
world:
  player: 1
  self: {x: -2450, y: 0, theta: 0, confidence: 0.9}
  ball: {seen: true, x: 1400, y: 150, vx: -75, vy: 0}
  game: {state: playing}
expect:
  - {tick: 1, behavior: guard_position, requests: {team: {role: goalie}}}
  - {tick: 2, behavior: guard_combo/guard_down}
  - {ticks: [3, 20], behavior: guard_combo/guard_down}
  - {ticks: [3, 20], some: true, requests: {motion: {kind: keyframe, name: guard_down_left}}}
  - {ticks: [21, 60], some: true, behavior: guard_combo/guard_up}
