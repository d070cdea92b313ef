# Kick-off placements for the Four-Legged League field (data/fields/fll2006.yaml); see
# data/kickoff/README.md for every key. The simulator's referee puts each robot here at the end
# of READY (manual placement), and each robot's self-locator seeds its particles here in SET,
# so the two read this one file and cannot drift apart.
#
# Team frame: origin at the centre spot, own goal at -x, x towards the goal the team attacks,
# y to the left when looking along +x. Millimetres; theta in radians (0: facing the attacked goal).
# The side comes from the GameController colour (protocol::gc::ownGoalSign: blue defends -x).
format: trot-kickoff
version: 1
name: Four-Legged League 2005-2006, four players

# Every player's slot.
slots:
  - player: 1           # goalie, on its goal line's centre
    x: -2511
    y: 0
    theta: 0
  - player: 2           # defender
    x: -1620
    y: 450
    theta: 0
  - player: 3           # forward, right
    x: -810
    y: -540
    theta: 0
  - player: 4           # forward, on the line from the centre spot to the own goal
    x: -405
    y: 0
    theta: 0

# The team that has the kick-off: these replace the slots above.
kicking:
  - player: 4           # at the centre circle, behind the ball
    x: -330
    y: 0
    theta: 0
